#include "render/frame_renderer.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <vector>

#include "core/hash.h"
#include "render/frame_scene.h"
#include "render/packet_tracer.h"

namespace shutter {

namespace {

constexpr int tile_size = 16;
constexpr int packet_side = 4;
constexpr int packet_size = packet_side * packet_side;

}  // namespace

FrameRenderer::FrameRenderer(const SceneGeometry& geometry, const Pattern& pattern,
                             const PixelFilter& filter, const RenderSettings& settings)
    : geometry_(geometry),
      pattern_(pattern),
      filter_(filter),
      settings_(settings),
      camera_(geometry.scene().camera, settings.width, settings.height) {}

Image FrameRenderer::render(std::int64_t frame, FrameStats* stats) const {
  const auto start = std::chrono::steady_clock::now();
  const int width = settings_.width, height = settings_.height;
  const auto spp = static_cast<std::size_t>(settings_.samples_per_pixel);
  const Shutter& shutter = settings_.shutter;
  const auto [open, close] = shutter.interval_of(frame, geometry_.scene().frame_duration());
  const FrameScene scene(geometry_, open, close);
  const PacketTracer tracer(scene, camera_, shutter, open, close);
  const auto built = std::chrono::steady_clock::now();
  const double support = 2.0 * filter_.radius();

  Image image(width, height);
  const int tiles_x = (width + tile_size - 1) / tile_size;
  const int tiles_y = (height + tile_size - 1) / tile_size;
  std::atomic<std::uint64_t> traced{0}, short_pixels{0};
  std::atomic<std::int64_t> tile_nanoseconds{0}, pattern_nanoseconds{0};
  using Clock = std::chrono::steady_clock;
  auto nanoseconds = [](Clock::duration d) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
  };

  const bool plain_mean = filter_.uniform();
  const Color background = geometry_.scene().background;

  tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
    const auto tile_start = Clock::now();
    enable_flush_denormals();
    // Grows to the largest packet a thread has seen and stays: no allocation per tile.
    thread_local std::vector<SamplePoint> points;
    if (points.size() < packet_size * spp) points.resize(packet_size * spp);
    SamplePoint* const lane_points = points.data();  // not a thread-local lookup per sample
    std::uint64_t tile_samples = 0, tile_short = 0;
    Clock::duration tile_pattern{};
    const int tx0 = (tile % tiles_x) * tile_size, ty0 = (tile / tiles_x) * tile_size;
    for (int by = ty0; by < std::min(ty0 + tile_size, height); by += packet_side) {
      for (int bx = tx0; bx < std::min(tx0 + tile_size, width); bx += packet_side) {
        std::size_t placed[packet_size] = {};
        // Sums in double: at reference sample counts (65,536 spp) float sums drift by 1e-3.
        double sum[packet_size][3] = {};
        double weight[packet_size] = {};
        const auto pattern_start = Clock::now();
        // The keys first, in a loop of their own: each is a chain of multiplications, and
        // apart from the pattern calls the sixteen chains run side by side.
        std::uint64_t keys[packet_size];
        for (int lane = 0; lane < packet_size; ++lane) {
          keys[lane] = pixel_key(settings_.seed, frame, bx + lane % packet_side,
                                 by + lane / packet_side);
        }
        // Lanes off the image get points too (the pattern is asked for the whole packet at
        // once), but none are traced.
        pattern_.generate_pixels(keys, {lane_points, packet_size * spp}, placed);
        for (int lane = 0; lane < packet_size; ++lane) {
          const int px = bx + lane % packet_side, py = by + lane / packet_side;
          if (px >= width || py >= height) {
            placed[lane] = 0;
          } else {
            tile_short += placed[lane] < spp;
          }
        }
        tile_pattern += Clock::now() - pattern_start;
        for (std::size_t k = 0; k < spp; ++k) {
          // The lanes of one packet: this sample index in each pixel of the 4x4 block.
          alignas(64) int valid[packet_size];
          alignas(64) RTCRayHit16 rays;
          for (int lane = 0; lane < packet_size; ++lane) {
            valid[lane] = k < placed[lane] ? -1 : 0;
            tile_samples += k < placed[lane];
          }
          // Every lane, without a branch, so that the ray arithmetic vectorises: Embree
          // ignores the rays of invalid lanes (off the image, or short of points), which are
          // made from stale points.
          FilmSample samples[packet_size];
          for (int lane = 0; lane < packet_size; ++lane) {
            const SamplePoint& p = lane_points[lane * spp + k];
            samples[lane] = {.x = bx + lane % packet_side + 0.5 + (p.x - 0.5) * support,
                             .y = by + lane / packet_side + 0.5 + (p.y - 0.5) * support,
                             .u = p.t};
          }
          tracer.prepare_packet(samples, rays.ray);
          tracer.intersect(valid, rays);
          for (int lane = 0; lane < packet_size; ++lane) {
            if (!valid[lane]) continue;
            const SamplePoint& p = lane_points[lane * spp + k];
            const double w =
                plain_mean ? 1.0 : filter_.weight((p.x - 0.5) * support, (p.y - 0.5) * support);
            const Color c = scene.color(rays, lane);
            sum[lane][0] += w * c.r;
            sum[lane][1] += w * c.g;
            sum[lane][2] += w * c.b;
            weight[lane] += w;
          }
        }
        for (int lane = 0; lane < packet_size; ++lane) {
          const int px = bx + lane % packet_side, py = by + lane / packet_side;
          if (px >= width || py >= height) continue;
          if (weight[lane] > 0) {
            const double inv = 1.0 / weight[lane];
            image.at(px, py) = {static_cast<float>(sum[lane][0] * inv),
                                static_cast<float>(sum[lane][1] * inv),
                                static_cast<float>(sum[lane][2] * inv)};
          } else {
            image.at(px, py) = background;
          }
        }
      }
    }
    traced.fetch_add(tile_samples, std::memory_order_relaxed);
    short_pixels.fetch_add(tile_short, std::memory_order_relaxed);
    pattern_nanoseconds.fetch_add(nanoseconds(tile_pattern), std::memory_order_relaxed);
    tile_nanoseconds.fetch_add(nanoseconds(Clock::now() - tile_start), std::memory_order_relaxed);
  });

  if (stats) {
    stats->samples = traced.load();
    stats->short_pixels = short_pixels.load();
    stats->seconds = std::chrono::duration<double>(Clock::now() - start).count();
    stats->build_seconds = std::chrono::duration<double>(built - start).count();
    stats->tile_seconds = tile_nanoseconds.load() * 1e-9;
    stats->pattern_seconds = pattern_nanoseconds.load() * 1e-9;
  }
  return image;
}

}  // namespace shutter
