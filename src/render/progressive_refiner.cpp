#include "render/progressive_refiner.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "render/frame_scene.h"
#include "render/packet_tracer.h"
#include "render/refinement_criteria.h"

namespace shutter {

namespace {

constexpr int tile_size = 16;
// The variance criterion may stop a refining pixel only from this many samples on: a small
// set's standard error is itself too noisy to trust.
constexpr std::size_t fewest_for_variance = 16;

}  // namespace

// A pixel's running estimate Σ f·w / Σ w and what the criteria know of its samples.
struct ProgressiveRefiner::PixelState {
  double sum[3] = {};
  double weight = 0;
  SampleSummary summary;
  int count = 0;
};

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

ProgressiveRefiner::~ProgressiveRefiner() = default;

Image ProgressiveRefiner::render(std::int64_t frame, FrameStats* stats) const {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const int width = settings_.width, height = settings_.height;
  const Shutter& shutter = settings_.shutter;
  const auto [open, close] = shutter.interval_of(frame, geometry_.scene().frame_duration());
  const FrameScene scene(geometry_, open, close);
  const PacketTracer tracer(scene, camera_, shutter, open, close);
  const auto built = Clock::now();
  const double support = 2.0 * filter_.radius();
  const auto initial = static_cast<std::size_t>(adaptive_.initial_spp);
  const auto most = static_cast<std::size_t>(adaptive_.max_spp);

  const int tiles_x = (width + tile_size - 1) / tile_size;
  const int tiles_y = (height + tile_size - 1) / tile_size;
  // The frame's pixel states, kept between frames: allocating them afresh costs a page fault
  // per 4 KiB, a good part of a frame at low sample counts.
  const std::lock_guard lock(frame_state_mutex_);
  std::vector<PixelState>& pixels = frame_state_;
  pixels.resize(static_cast<std::size_t>(width) * height);  // reset tile by tile, below
  auto state = [&](int x, int y) -> PixelState& {
    return pixels[static_cast<std::size_t>(y) * width + x];
  };

  struct Request {
    PixelState* pixel;
    double weight;  // the filter's, at the sample's offset
  };
  struct Growth {
    int x, y;
    std::size_t want;  // points the pixel has after this round
  };
  struct TileBuffers {
    std::vector<SamplePoint> points;  // tile_size² sets of `most` points
    std::vector<Growth> growing;
    std::vector<FilmSample> film;
    std::vector<Request> requests;
    std::vector<SampleValue> values;
  };
  auto points_of = [&](TileBuffers& b, int tx, int ty) {
    return &b.points[(static_cast<std::size_t>(ty) * tile_size + tx) * most];
  };
  const bool plain_mean = filter_.uniform();
  tbb::enumerable_thread_specific<TileBuffers> buffers;
  std::atomic<std::uint64_t> traced{0};
  std::atomic<std::int64_t> tile_nanoseconds{0}, pattern_nanoseconds{0};
  auto nanoseconds = [](Clock::duration d) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
  };
  auto each_tile = [&](auto&& body) {
    tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
      const auto tile_start = Clock::now();
      enable_flush_denormals();
      TileBuffers& b = buffers.local();
      b.points.resize(static_cast<std::size_t>(tile_size) * tile_size * most);
      const int x0 = (tile % tiles_x) * tile_size, y0 = (tile / tiles_x) * tile_size;
      const int x1 = std::min(x0 + tile_size, width), y1 = std::min(y0 + tile_size, height);
      body(x0, y0, x1, y1, b);
      tile_nanoseconds.fetch_add(nanoseconds(Clock::now() - tile_start), std::memory_order_relaxed);
    });
  };
  // One round over a tile: each pixel that `wants` more takes points [have, want) of its own
  // set, and all of them go out together, in packets, in pixel order.
  auto round = [&](int x0, int y0, int x1, int y1, TileBuffers& b, auto&& wants) {
    b.film.clear();
    b.requests.clear();
    b.growing.clear();
    // Points first, timed as a whole: a clock reading and a shared counter per pixel cost
    // more than many patterns' points.
    const auto pattern_start = Clock::now();
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const auto have = static_cast<std::size_t>(state(x, y).count);
        const std::size_t want = wants(x, y, have);
        if (want <= have) continue;
        if (have == 0 || have == initial) {
          // A pixel's set is generated once per phase: progressive, so its first `initial`
          // points are the prefix of its `most`.
          pattern_.generate(pixel_key(settings_.seed, frame, x, y),
                            {points_of(b, x - x0, y - y0), have == 0 ? initial : most});
        }
        b.growing.push_back({x, y, want});
      }
    }
    pattern_nanoseconds.fetch_add(nanoseconds(Clock::now() - pattern_start),
                                  std::memory_order_relaxed);
    for (const Growth& g : b.growing) {
      PixelState& s = state(g.x, g.y);
      const SamplePoint* points = points_of(b, g.x - x0, g.y - y0);
      for (auto k = static_cast<std::size_t>(s.count); k < g.want; ++k) {
        const SamplePoint& p = points[k];
        const double dx = (p.x - 0.5) * support, dy = (p.y - 0.5) * support;
        b.film.push_back({.x = g.x + 0.5 + dx, .y = g.y + 0.5 + dy, .u = p.t});
        b.requests.push_back({&s, plain_mean ? 1.0 : filter_.weight(dx, dy)});
      }
      s.count = static_cast<int>(g.want);
    }
    b.values.resize(b.film.size());
    tracer.trace_all(b.film, b.values);
    for (std::size_t i = 0; i < b.film.size(); ++i) {
      PixelState& s = *b.requests[i].pixel;
      const double w = b.requests[i].weight;
      s.sum[0] += w * b.values[i].color.r;
      s.sum[1] += w * b.values[i].color.g;
      s.sum[2] += w * b.values[i].color.b;
      s.weight += w;
      s.summary.add(b.values[i]);
    }
    traced.fetch_add(b.film.size(), std::memory_order_relaxed);
    return b.film.size();
  };

  // Initial phase: every pixel's first points, after its state is reset (here, in parallel
  // and while the tile is in cache, rather than 120 bytes a pixel in one pass before).
  each_tile([&](int x0, int y0, int x1, int y1, TileBuffers& b) {
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) state(x, y) = PixelState{};
    }
    round(x0, y0, x1, y1, b, [&](int, int, std::size_t) { return initial; });
  });
  // Which pixels refine: those within two pixels of a 3x3 block whose initial samples
  // disagree, decided for all before any pixel refines (so the decision does not depend on
  // the order pixels are visited in). The second pixel of reach matters under motion blur: a
  // trail that covers a tenth of each pixel's shutter leaves all 36 initial samples of a 3x3
  // block agreeing for 1.5% of its pixels, each then wrong by a tenth, an error floor (RMSE
  // 0.012 on the benchmark wheel) that no --max-spp lowers; 100 samples of 5x5 all miss it
  // for 0.001%.
  std::vector<char> block_disagrees(pixels.size()), refine(pixels.size());
  auto over_neighbours = [&](int x, int y, auto&& visit) {
    for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny) {
      for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) visit(nx, ny);
    }
  };
  auto index = [&](int x, int y) { return static_cast<std::size_t>(y) * width + x; };
  // Each 3x3 block's summary in two passes of three merges, along rows and then down
  // columns, by strips of rows that each keep the row merges they need to themselves.
  constexpr int strip = 16;
  tbb::parallel_for(0, (height + strip - 1) / strip, [&](int s) {
    const int y0 = s * strip, y1 = std::min(height, y0 + strip);
    const int r0 = std::max(0, y0 - 1), r1 = std::min(height, y1 + 1);
    thread_local std::vector<SampleSummary> along_rows;
    along_rows.assign(static_cast<std::size_t>(r1 - r0) * width, SampleSummary{});
    for (int y = r0; y < r1; ++y) {
      for (int x = 0; x < width; ++x) {
        SampleSummary& row = along_rows[static_cast<std::size_t>(y - r0) * width + x];
        for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) {
          row.merge(state(nx, y).summary);
        }
      }
    }
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < width; ++x) {
        SampleSummary around;
        for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny) {
          around.merge(along_rows[static_cast<std::size_t>(ny - r0) * width + x]);
        }
        block_disagrees[index(x, y)] = around.needs_refinement(adaptive_.criteria);
      }
    }
  });
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      bool any = false;
      over_neighbours(x, y, [&](int nx, int ny) { any |= block_disagrees[index(nx, ny)] != 0; });
      refine[index(x, y)] = any;
    }
  });
  // Refinement phase: rounds in which each refining pixel doubles its points, the next ones
  // of the same sequence, up to max_spp; then the tile's pixels are final. Only the variance
  // criterion stops a pixel sooner. A pixel's own samples agreeing must not: in a motion
  // trail that covers a tenth of a pixel's shutter, 16 samples all miss it often enough to
  // leave an error floor no max_spp lowers (measured on the benchmark wheel at 64 and 256
  // max spp: RMSE 0.0121 and 0.0103 when agreement stopped pixels from 16 samples on, 0.0071
  // and 0.0027 without).
  Image image(width, height);
  Image map = adaptive_.record_map ? Image(width, height) : Image();
  RefinementCriteria variance_only{.contrast = false, .variance = true, .object = false,
                                   .signature = false, .trace_hash = false};
  variance_only.variance_threshold = adaptive_.criteria.variance_threshold;
  each_tile([&](int x0, int y0, int x1, int y1, TileBuffers& b) {
    auto wants = [&](int x, int y, std::size_t have) -> std::size_t {
      if (!refine[index(x, y)] || have >= most) return 0;
      if (adaptive_.criteria.variance && have >= fewest_for_variance &&
          !state(x, y).summary.needs_refinement(variance_only)) {
        return 0;
      }
      return std::min(most, std::max(have + 1, 2 * have));
    };
    while (round(x0, y0, x1, y1, b, wants) > 0) {
    }
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const PixelState& s = state(x, y);
        image.at(x, y) = s.weight > 0 ? Color{static_cast<float>(s.sum[0] / s.weight),
                                              static_cast<float>(s.sum[1] / s.weight),
                                              static_cast<float>(s.sum[2] / s.weight)}
                                      : geometry_.scene().background;
        if (adaptive_.record_map) {
          const float depth =
              most > initial ? static_cast<float>(s.count - adaptive_.initial_spp) /
                                   static_cast<float>(most - initial)
                             : 0.0f;
          map.at(x, y) = {depth, depth, depth};
        }
      }
    }
  });

  if (stats) {
    stats->samples = traced.load();
    stats->tile_seconds = tile_nanoseconds.load() * 1e-9;
    stats->pattern_seconds = pattern_nanoseconds.load() * 1e-9;
    stats->possible_samples = static_cast<std::uint64_t>(width) * height * most;
    stats->seconds = std::chrono::duration<double>(Clock::now() - start).count();
    stats->build_seconds = std::chrono::duration<double>(built - start).count();
    stats->refinement_map = std::move(map);
  }
  return image;
}

}  // namespace shutter
