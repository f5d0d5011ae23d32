#include "render/packet_tracer.h"

#include "core/dcheck.h"

#include <algorithm>

namespace shutter {

void PacketTracer::intersect(const int* valid, RTCRayHit16& rays) const {
  for (std::size_t lane = 0; lane < packet_size; ++lane) {
    rays.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    rays.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
  scene_.intersect(valid, rays);
}

void PacketTracer::trace(std::span<const FilmSample> samples, std::span<SampleValue> values,
                         std::span<SampleHit> hits) const {
  SHUTTER_DCHECK(samples.size() <= packet_size && values.size() >= samples.size());
  SHUTTER_DCHECK(hits.empty() || hits.size() >= samples.size());
  alignas(64) int valid[packet_size];
  alignas(64) RTCRayHit16 rays;
  for (std::size_t lane = 0; lane < packet_size; ++lane) {
    valid[lane] = lane < samples.size() ? -1 : 0;
  }
  if (samples.size() == packet_size) {
    prepare_packet(samples.first<packet_size>(), rays.ray);
  } else {
    for (std::size_t lane = 0; lane < samples.size(); ++lane) {
      prepare(rays.ray, static_cast<int>(lane), samples[lane]);
    }
  }
  intersect(valid, rays);
  for (std::size_t lane = 0; lane < samples.size(); ++lane) {
    scene_.shade(rays, static_cast<int>(lane), values[lane]);
  }
  if (hits.empty()) return;
  for (std::size_t lane = 0; lane < samples.size(); ++lane) {
    if (values[lane].object == 0) continue;
    const int l = static_cast<int>(lane);
    hits[lane] = {hit_point(rays, l), seen_at(rays, l)};
  }
}

void PacketTracer::trace_all(std::span<const FilmSample> samples, std::span<SampleValue> values,
                             std::span<SampleHit> hits) const {
  for (std::size_t begin = 0; begin < samples.size(); begin += packet_size) {
    const std::size_t count = std::min(packet_size, samples.size() - begin);
    trace(samples.subspan(begin, count), values.subspan(begin, count),
          hits.empty() ? hits : hits.subspan(begin, count));
  }
}

}  // namespace shutter
