#include "render/packet_tracer.h"

#include <algorithm>
#include <limits>

namespace shutter {

void PacketTracer::trace(std::span<const FilmSample> samples,
                         std::span<SampleValue> values) const {
  alignas(64) int valid[packet_size];
  alignas(64) RTCRayHit16 rays;
  for (std::size_t lane = 0; lane < packet_size; ++lane) {
    rays.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    rays.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    valid[lane] = lane < samples.size() ? -1 : 0;
    if (!valid[lane]) continue;
    const FilmSample& s = samples[lane];
    // Where in the open interval this sample looks, after the shutter's shape: both the
    // camera (absolute time) and Embree's motion blur (time in [0, 1]) use it.
    const double warped = shutter_.instantaneous() ? 0.0 : shutter_.warp(s.u);
    const Ray ray = camera_.ray(s.x, s.y, open_ + warped * (close_ - open_));
    rays.ray.org_x[lane] = static_cast<float>(ray.origin.x);
    rays.ray.org_y[lane] = static_cast<float>(ray.origin.y);
    rays.ray.org_z[lane] = static_cast<float>(ray.origin.z);
    rays.ray.dir_x[lane] = static_cast<float>(ray.direction.x);
    rays.ray.dir_y[lane] = static_cast<float>(ray.direction.y);
    rays.ray.dir_z[lane] = static_cast<float>(ray.direction.z);
    rays.ray.tnear[lane] = 0.0f;
    rays.ray.tfar[lane] = std::numeric_limits<float>::infinity();
    rays.ray.time[lane] = static_cast<float>(warped);
    rays.ray.mask[lane] = ~0u;
    rays.ray.flags[lane] = 0;
    rays.ray.id[lane] = static_cast<unsigned>(lane);
  }
  scene_.intersect(valid, rays);
  for (std::size_t lane = 0; lane < samples.size(); ++lane) {
    scene_.shade(rays, static_cast<int>(lane), values[lane]);
  }
}

void PacketTracer::trace_all(std::span<const FilmSample> samples,
                             std::span<SampleValue> values) const {
  for (std::size_t begin = 0; begin < samples.size(); begin += packet_size) {
    const std::size_t count = std::min(packet_size, samples.size() - begin);
    trace(samples.subspan(begin, count), values.subspan(begin, count));
  }
}

}  // namespace shutter
