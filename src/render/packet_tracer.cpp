#include "render/packet_tracer.h"

#include <algorithm>
#include <limits>

namespace shutter {

void PacketTracer::prepare(RTCRay16& rays, int lane, const FilmSample& s) const {
  // Where in the open interval this sample looks, after the shutter's shape: both the
  // camera (absolute time) and Embree's motion blur (time in [0, 1]) use it.
  const double warped = shutter_.instantaneous() ? 0.0 : shutter_.warp(s.u);
  const Ray ray = camera_.ray(s.x, s.y, open_ + warped * (close_ - open_));
  rays.org_x[lane] = static_cast<float>(ray.origin.x);
  rays.org_y[lane] = static_cast<float>(ray.origin.y);
  rays.org_z[lane] = static_cast<float>(ray.origin.z);
  rays.dir_x[lane] = static_cast<float>(ray.direction.x);
  rays.dir_y[lane] = static_cast<float>(ray.direction.y);
  rays.dir_z[lane] = static_cast<float>(ray.direction.z);
  rays.tnear[lane] = 0.0f;
  rays.tfar[lane] = std::numeric_limits<float>::infinity();
  rays.time[lane] = static_cast<float>(warped);
  rays.mask[lane] = ~0u;
  rays.flags[lane] = 0;
  rays.id[lane] = static_cast<unsigned>(lane);
}

void PacketTracer::trace(std::span<const FilmSample> samples,
                         std::span<SampleValue> values) const {
  alignas(64) int valid[packet_size];
  alignas(64) RTCRayHit16 rays;
  for (std::size_t lane = 0; lane < packet_size; ++lane) {
    rays.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    rays.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    valid[lane] = lane < samples.size() ? -1 : 0;
    if (!valid[lane]) continue;
    prepare(rays.ray, static_cast<int>(lane), samples[lane]);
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
