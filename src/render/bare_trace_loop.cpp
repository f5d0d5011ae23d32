#include "render/bare_trace_loop.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <vector>

#include "core/hash.h"
#include "render/traced_frame.h"
#include "scene/camera.h"

namespace shutter {

namespace {

constexpr int packet_side = 4;
constexpr int packet_size = packet_side * packet_side;

struct alignas(64) PreparedPacket {
  int valid[packet_size];
  RTCRay16 rays;
};

}  // namespace

BareTraceResult time_bare_trace_loop(const SceneGeometry& geometry, const Pattern& pattern,
                                     double filter_radius, const RenderSettings& settings,
                                     std::int64_t frame) {
  const int width = settings.width, height = settings.height;
  const auto spp = static_cast<std::size_t>(settings.samples_per_pixel);
  const Camera camera(geometry.scene().camera, width, height);
  FrameMeter untimed;  // the loop times itself, below
  const TracedFrame traced(geometry, camera, settings.shutter, frame, untimed);
  const PacketTracer& tracer = traced.tracer();
  const double support = 2.0 * filter_radius;

  // Prepared outside the timing: the packets the renderer would build, block by block.
  const int blocks_x = (width + packet_side - 1) / packet_side;
  const int blocks_y = (height + packet_side - 1) / packet_side;
  std::vector<PreparedPacket> packets(static_cast<std::size_t>(blocks_x) * blocks_y * spp);
  std::uint64_t rays = 0;
  std::vector<SamplePoint> points(spp);
  for (int block = 0; block < blocks_x * blocks_y; ++block) {
    const int bx = (block % blocks_x) * packet_side, by = (block / blocks_x) * packet_side;
    for (int lane = 0; lane < packet_size; ++lane) {
      const int px = bx + lane % packet_side, py = by + lane / packet_side;
      const bool inside = px < width && py < height;
      const std::size_t placed =
          inside ? pattern.generate(pixel_key(settings.seed, frame, px, py), points) : 0;
      for (std::size_t k = 0; k < spp; ++k) {
        PreparedPacket& p = packets[static_cast<std::size_t>(block) * spp + k];
        p.valid[lane] = k < placed ? -1 : 0;
        if (!p.valid[lane]) continue;
        tracer.prepare(p.rays, lane, film_sample(px, py, points[k], support));
        ++rays;
      }
    }
  }

  // Timed: copy each packet's rays in, intersect, nothing else; in grains of 16 blocks, the
  // renderer's tile size.
  const std::size_t per_tile = 16 * spp;
  const auto start = std::chrono::steady_clock::now();
  tbb::parallel_for(std::size_t{0}, (packets.size() + per_tile - 1) / per_tile, [&](std::size_t t) {
    enable_flush_denormals();
    alignas(64) RTCRayHit16 hit;
    for (std::size_t i = t * per_tile; i < std::min(packets.size(), (t + 1) * per_tile); ++i) {
      hit.ray = packets[i].rays;
      for (int lane = 0; lane < packet_size; ++lane) {
        hit.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        hit.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
      }
      traced.scene().intersect(packets[i].valid, hit);
    }
  });
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  return {.rays = rays, .seconds = took.count()};
}

}  // namespace shutter
