#include "render/frame_renderer.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "core/hash.h"
#include "filter/positive_lobe.h"
#include "render/pixel_passes.h"
#include "render/tile_loop.h"
#include "sampling/pattern_factory.h"

namespace shutter {

namespace {

constexpr int packet_side = 4;
constexpr int packet_size = packet_side * packet_side;

}  // namespace

FrameRenderer::FrameRenderer(const SceneGeometry& geometry, const Pattern& pattern,
                             const PixelFilter& filter, const RenderSettings& settings)
    : geometry_(geometry),
      pattern_(pattern),
      filter_(filter),
      settings_(settings),
      camera_(geometry.scene().camera, settings.width, settings.height),
      follows_motion_(pattern.traits().follows_motion && !settings.shutter.instantaneous()),
      pass_writer_(settings_.passes, camera_, geometry.parts(), geometry.scene().frame_duration()),
      matte_names_(matte_names(geometry.parts())) {
  check_point_count(pattern, static_cast<std::size_t>(settings.samples_per_pixel), "--spp");
}

RenderedFrame FrameRenderer::render_frame(std::int64_t frame, FrameStats* stats) const {
  FrameMeter meter;
  const TracedFrame traced(geometry_, camera_, settings_.shutter, frame, meter);
  const auto spp = static_cast<std::size_t>(settings_.samples_per_pixel);
  std::optional<PixelMotionField> motion;
  if (follows_motion_)
    motion.emplace(geometry_.scene(), camera_, traced.exposure(), filter_.radius());
  RenderedFrame out{
      .beauty = Image(settings_.width, settings_.height),
      .passes = frame_passes(settings_.passes, settings_.width, settings_.height, matte_names_)};
  for_each_tile(TileGrid(settings_.width, settings_.height), meter,
                [&](const TileRect& tile, TileCounters& counters) {
                  // Grows to the largest packet a thread has seen and stays: no allocation per
                  // tile.
                  thread_local std::vector<SamplePoint> points;
                  if (points.size() < packet_size * spp) points.resize(packet_size * spp);
                  for (int by = tile.y0; by < tile.y1; by += packet_side) {
                    for (int bx = tile.x0; bx < tile.x1; bx += packet_side) {
                      render_packet(traced, motion ? &*motion : nullptr, frame, bx, by,
                                    points.data(), out, counters);
                    }
                  }
                });
  meter.finish(stats);
  return out;
}

void FrameRenderer::render_packet(const TracedFrame& traced, const PixelMotionField* motion,
                                  std::int64_t frame, int bx, int by, SamplePoint* lane_points,
                                  RenderedFrame& out, TileCounters& counters) const {
  const int width = settings_.width, height = settings_.height;
  const auto spp = static_cast<std::size_t>(settings_.samples_per_pixel);
  const double support = 2.0 * filter_.radius();
  const bool plain_mean = filter_.uniform();
  const double negative_share = filter_.negative_share();
  std::size_t placed[packet_size] = {};
  // Sums in double: at reference sample counts (65,536 spp) float sums drift by 1e-3.
  double sum[packet_size][3] = {};
  double weight[packet_size] = {};
  PositiveLobe lobes[packet_size];  // only for filters with negative lobes
  const PassSet& passes = settings_.passes;
  // Kept by the thread, so that their match lists do not allocate per packet.
  thread_local PixelPassSums thread_sums[packet_size];
  // Taken once: every use of a thread_local goes through its initialisation check.
  PixelPassSums* const pass_sums = thread_sums;
  // The sample count is known without looking at the samples.
  const bool per_sample = pass_writer_.per_sample();
  if (per_sample) {
    for (int lane = 0; lane < packet_size; ++lane) pass_sums[lane].clear();
  }
  const auto pattern_start = FrameMeter::Clock::now();
  // The keys first, in a loop of their own: each is a chain of multiplications, and apart
  // from the pattern calls the sixteen chains run side by side.
  std::uint64_t keys[packet_size];
  for (int lane = 0; lane < packet_size; ++lane) {
    keys[lane] = pixel_key(settings_.seed, frame, bx + lane % packet_side, by + lane / packet_side);
  }
  // Lanes off the image get points too (the pattern is asked for the whole packet at once),
  // but none are traced.
  if (motion) {
    pattern_.generate_moving_pixels(keys, motion->at(bx, by, packet_side),
                                    {lane_points, packet_size * spp}, placed);
  } else {
    pattern_.generate_pixels(keys, {lane_points, packet_size * spp}, placed);
  }
  for (int lane = 0; lane < packet_size; ++lane) {
    const int px = bx + lane % packet_side, py = by + lane / packet_side;
    if (px >= width || py >= height) {
      placed[lane] = 0;
    } else {
      counters.short_pixels += placed[lane] < spp;
    }
  }
  counters.pattern_time += FrameMeter::Clock::now() - pattern_start;
  for (std::size_t k = 0; k < spp; ++k) {
    // The lanes of one packet: this sample index in each pixel of the 4x4 block.
    alignas(64) int valid[packet_size];
    alignas(64) RTCRayHit16 rays;
    for (int lane = 0; lane < packet_size; ++lane) {
      valid[lane] = k < placed[lane] ? -1 : 0;
      counters.samples += k < placed[lane];
    }
    // Every lane, without a branch, so that the ray arithmetic vectorises: Embree ignores the
    // rays of invalid lanes (off the image, or short of points), which are made from stale
    // points.
    FilmSample samples[packet_size];
    for (int lane = 0; lane < packet_size; ++lane) {
      samples[lane] = film_sample(bx + lane % packet_side, by + lane / packet_side,
                                  lane_points[lane * spp + k], support);
    }
    traced.tracer().prepare_packet(samples, rays.ray);
    traced.tracer().intersect(valid, rays);
    for (int lane = 0; lane < packet_size; ++lane) {
      if (!valid[lane]) continue;
      const SamplePoint& p = lane_points[lane * spp + k];
      const double w =
          plain_mean ? 1.0
                     : filter_.weight(support_offset(p.x, support), support_offset(p.y, support));
      const Part* part = traced.scene().part_hit(rays, lane);
      const Color c = traced.scene().color_of(part, rays, lane);
      sum[lane][0] += w * c.r;
      sum[lane][1] += w * c.g;
      sum[lane][2] += w * c.b;
      weight[lane] += w;
      if (negative_share > 0) lobes[lane].add(c, w);
      if (per_sample && part) {
        pass_writer_.add(pass_sums[lane], part->object_id, w, [&] {
          return SampleHit{traced.tracer().hit_point(rays, lane), traced.tracer().seen_at(rays, lane)};
        });
      }
    }
  }
  Image& image = out.beauty;
  for (int lane = 0; lane < packet_size; ++lane) {
    const int px = bx + lane % packet_side, py = by + lane / packet_side;
    if (px >= width || py >= height) continue;
    if (passes.any()) {
      const bool positive_only = negative_share > 0 &&
                                 takes_positive_lobe(weight[lane], lobes[lane], negative_share);
      pass_writer_.write(pass_sums[lane], weight[lane], lobes[lane].weight, positive_only,
                         placed[lane], static_cast<std::size_t>(py) * width + px, out.passes);
    }
    if (negative_share > 0) {
      image.at(px, py) = guarded_estimate(sum[lane], weight[lane], lobes[lane], negative_share)
                             .value_or(geometry_.scene().background);
    } else if (weight[lane] > 0) {
      const double inv = 1.0 / weight[lane];
      image.at(px, py) = {static_cast<float>(sum[lane][0] * inv),
                          static_cast<float>(sum[lane][1] * inv),
                          static_cast<float>(sum[lane][2] * inv)};
    } else {
      image.at(px, py) = geometry_.scene().background;
    }
  }
}

}  // namespace shutter
