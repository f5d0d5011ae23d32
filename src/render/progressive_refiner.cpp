#include "render/progressive_refiner.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "render/frame_scene.h"
#include "render/packet_tracer.h"
#include "render/refinement_criteria.h"

namespace shutter {

namespace {

constexpr int tile_size = 16;
// A refining pixel's own samples agreeing stops it only from this many samples on: fewer
// agree too often by chance where a blurred edge covers a small part of the pixel (at a
// tenth, 4 samples all miss it two times in three), and every such stop is a biased pixel.
// Measured on the wagon wheel, frame 40, 360° shutter: stopping from 4 samples on left an
// RMSE of 0.0157 against exact at 16 spp on average, from 16 on 0.0053 at 18 spp.
constexpr std::size_t trusted_agreement = 16;

// A pixel's running estimate Σ f·w / Σ w and what the criteria know of its samples.
struct PixelState {
  double sum[3] = {};
  double weight = 0;
  SampleSummary summary;
  int count = 0;
};

}  // namespace

ProgressiveRefiner::ProgressiveRefiner(const SceneGeometry& geometry, const Pattern& pattern,
                                       const PixelFilter& filter, const RenderSettings& settings,
                                       const AdaptiveSettings& adaptive)
    : geometry_(geometry),
      pattern_(pattern),
      filter_(filter),
      settings_(settings),
      adaptive_(adaptive),
      camera_(geometry.scene().camera, settings.width, settings.height) {
  if (!pattern.traits().progressive) {
    throw InputError("--refiner progressive adds points to a pixel's set, which needs a "
                     "progressive pattern (best-candidate, halton or sobol); " +
                     pattern.name() + " is not: its set changes with the number of points");
  }
  if (adaptive.initial_spp < 1 || adaptive.initial_spp > 5) {
    throw InputError("--initial-spp must be from 1 to 5");
  }
  if (adaptive.max_spp < adaptive.initial_spp) {
    throw InputError("--max-spp must be at least --initial-spp");
  }
}

Image ProgressiveRefiner::render(std::int64_t frame, FrameStats* stats) const {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const int width = settings_.width, height = settings_.height;
  const double duration = geometry_.scene().frame_duration();
  const double frame_time = static_cast<double>(frame) * duration;
  const Shutter& shutter = settings_.shutter;
  const double open = shutter.time_at(0, frame_time, duration);
  const double close = shutter.time_at(1, frame_time, duration);
  const FrameScene scene(geometry_, open, close);
  const PacketTracer tracer(scene, camera_, shutter, open, close);
  const auto built = Clock::now();
  const double support = 2.0 * filter_.radius();
  const auto initial = static_cast<std::size_t>(adaptive_.initial_spp);
  const auto most = static_cast<std::size_t>(adaptive_.max_spp);

  std::vector<PixelState> pixels(static_cast<std::size_t>(width) * height);
  auto state = [&](int x, int y) -> PixelState& {
    return pixels[static_cast<std::size_t>(y) * width + x];
  };
  const int tiles_x = (width + tile_size - 1) / tile_size;
  const int tiles_y = (height + tile_size - 1) / tile_size;
  // One round over a tile: each pixel that `wants` more gets points [have, want) of its own
  // set, and all of them go out together, in packets, in pixel order.
  struct Request {
    int x, y;
    double dx, dy;
  };
  auto tile_round = [&](int tile, auto&& wants, std::vector<SamplePoint>& points,
                        std::vector<FilmSample>& film, std::vector<Request>& requests,
                        std::vector<SampleValue>& values) {
    film.clear();
    requests.clear();
    const int x0 = (tile % tiles_x) * tile_size, y0 = (tile / tiles_x) * tile_size;
    for (int y = y0; y < std::min(y0 + tile_size, height); ++y) {
      for (int x = x0; x < std::min(x0 + tile_size, width); ++x) {
        PixelState& s = state(x, y);
        const auto have = static_cast<std::size_t>(s.count);
        const std::size_t want = wants(x, y, have);
        if (want <= have) continue;
        const std::size_t placed =
            pattern_.generate(pixel_key(settings_.seed, frame, x, y), {points.data(), want});
        for (std::size_t k = have; k < placed; ++k) {
          const SamplePoint& p = points[k];
          const double dx = (p.x - 0.5) * support, dy = (p.y - 0.5) * support;
          film.push_back({.x = x + 0.5 + dx, .y = y + 0.5 + dy, .u = p.t});
          requests.push_back({x, y, dx, dy});
        }
        s.count = static_cast<int>(want);
      }
    }
    values.resize(film.size());
    tracer.trace_all(film, values);
    for (std::size_t i = 0; i < film.size(); ++i) {
      PixelState& s = state(requests[i].x, requests[i].y);
      const double w = filter_.weight(requests[i].dx, requests[i].dy);
      s.sum[0] += w * values[i].color.r;
      s.sum[1] += w * values[i].color.g;
      s.sum[2] += w * values[i].color.b;
      s.weight += w;
      s.summary.add(values[i]);
    }
    return film.size();
  };
  struct Buffers {
    std::vector<SamplePoint> points;
    std::vector<FilmSample> film;
    std::vector<Request> requests;
    std::vector<SampleValue> values;
  };
  tbb::enumerable_thread_specific<Buffers> buffers;
  auto each_tile = [&](auto&& body) {
    tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
      enable_flush_denormals();
      Buffers& b = buffers.local();
      b.points.resize(most);
      body(tile, b.points, b.film, b.requests, b.values);
    });
  };

  // Initial phase: every pixel's first points.
  each_tile([&](int tile, auto&... buffers) {
    tile_round(tile, [&](int, int, std::size_t) { return initial; }, buffers...);
  });
  // Which pixels refine: those whose initial samples disagree with each other or with those
  // of the eight pixels around, decided for all before any pixel refines (so the decision
  // does not depend on the order pixels are visited in).
  std::vector<char> refine(pixels.size());
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      SampleSummary around;
      for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny) {
        for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) {
          around.merge(state(nx, ny).summary);
        }
      }
      refine[static_cast<std::size_t>(y) * width + x] =
          around.needs_refinement(adaptive_.criteria);
    }
  });
  // Refinement phase: rounds in which each refining pixel doubles its points, the next ones
  // of the same sequence, until its own samples agree or it holds max_spp.
  each_tile([&](int tile, auto&... buffers) {
    for (;;) {
      const std::size_t taken = tile_round(
          tile,
          [&](int x, int y, std::size_t have) -> std::size_t {
            if (!refine[static_cast<std::size_t>(y) * width + x] || have >= most) return 0;
            if (have >= trusted_agreement &&
                !state(x, y).summary.needs_refinement(adaptive_.criteria)) {
              return 0;
            }
            return std::min(most, std::max(have + 1, 2 * have));
          },
          buffers...);
      if (taken == 0) break;
    }
  });

  Image image(width, height);
  Image map = adaptive_.record_map ? Image(width, height) : Image();
  std::uint64_t traced = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const PixelState& s = state(x, y);
      traced += static_cast<std::uint64_t>(s.count);
      image.at(x, y) = s.weight > 0 ? Color{static_cast<float>(s.sum[0] / s.weight),
                                            static_cast<float>(s.sum[1] / s.weight),
                                            static_cast<float>(s.sum[2] / s.weight)}
                                    : geometry_.scene().background;
      if (adaptive_.record_map) {
        const float depth = most > initial ? static_cast<float>(s.count - adaptive_.initial_spp) /
                                                 static_cast<float>(most - initial)
                                           : 0.0f;
        map.at(x, y) = {depth, depth, depth};
      }
    }
  }
  if (stats) {
    stats->samples = traced;
    stats->possible_samples = static_cast<std::uint64_t>(width) * height * most;
    stats->seconds = std::chrono::duration<double>(Clock::now() - start).count();
    stats->build_seconds = std::chrono::duration<double>(built - start).count();
    stats->refinement_map = std::move(map);
  }
  return image;
}

}  // namespace shutter
