#include "render/progressive_refiner.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <span>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "core/huge_page_allocator.h"
#include "filter/positive_lobe.h"
#include "render/part.h"
#include "render/pixel_pass_writer.h"
#include "render/pixel_passes.h"
#include "render/refinement_criteria.h"
#include "render/tile_loop.h"
#include "render/traced_frame.h"
#include "sampling/pattern_factory.h"

namespace shutter {

// A pixel's running estimate Σ f·w / Σ w and what the criteria know of its samples.
struct ProgressivePixel {
  double sum[3] = {};
  double weight = 0;
  PositiveLobe lobe;           // only for filters with negative lobes
  SampleSummary summary;       // of its initial samples: what the choice of refining reads
  LuminanceMoments luminance;  // of all its samples, for the variance criterion only
  int count = 0;
  PixelPassSums passes;  // only for the passes sums are kept for (PixelPassWriter)

  // A fresh pixel that keeps its passes' storage: the states are reused frame after frame.
  void reset() {
    PixelPassSums kept = std::move(passes);
    kept.clear();
    *this = ProgressivePixel{};
    passes = std::move(kept);
  }
};

namespace {

// The variance criterion may stop a refining pixel only from this many samples on: a small
// set's standard error is itself too noisy to trust.
constexpr std::size_t fewest_for_variance = 16;
constexpr int tile_size = TileGrid::tile_size;

// A thread's working memory for the tiles it renders.
struct TileBuffers {
  struct Growth {
    int x, y;
    std::size_t have, want;  // points the pixel has before and after this round
  };
  std::vector<SamplePoint> points;  // tile_size² sets of `most` points
  std::vector<Growth> growing;      // in the order their samples are in `film`
  std::vector<FilmSample> film;
  std::vector<double> weights;  // the filter's at each sample's offset; empty for a flat one
  std::vector<SampleValue> values;
  std::vector<SampleHit> hits;  // only for the passes that need them
};

}  // namespace

// A few hundred bytes a pixel, all faulted in on a render's first frame: in huge pages.
using PixelStates = std::vector<ProgressivePixel, HugePageAllocator<ProgressivePixel>>;

struct ProgressiveScratch {
  PixelStates pixels;
  tbb::enumerable_thread_specific<TileBuffers> buffers;
};

namespace {

// One frame's refinement, in three phases: every pixel's initial points; the choice of the
// pixels that refine, made for all before any refines, so that it does not depend on the
// order pixels are visited in; then rounds in which each refining pixel doubles its points.
class ProgressiveFrame {
 public:
  ProgressiveFrame(const ProgressiveRefiner::Config& config, const PacketTracer& tracer,
                   const PixelPassWriter& pass_writer, std::int64_t frame,
                   ProgressiveScratch& scratch)
      : c_(config),
        tracer_(tracer),
        pass_writer_(pass_writer),
        frame_(frame),
        width_(config.settings.width),
        height_(config.settings.height),
        initial_(static_cast<std::size_t>(config.adaptive.initial_spp)),
        most_(static_cast<std::size_t>(config.adaptive.max_spp)),
        support_(2.0 * config.filter.radius()),
        plain_mean_(config.filter.uniform()),
        negative_share_(config.filter.negative_share()),
        stops_on_variance_(config.adaptive.criteria.variance),
        per_sample_passes_(pass_writer.per_sample()),
        hits_(pass_writer.needs_hits()),
        pixels_(scratch.pixels),
        buffers_(scratch.buffers) {
    pixels_.resize(static_cast<std::size_t>(width_) * height_);  // reset tile by tile
  }

  // Every pixel's first points, after its state is reset (here, in parallel and while the
  // tile is in cache, rather than in one pass before).
  void initial_phase(FrameMeter& meter) {
    for_each_tile(grid(), meter, [&](const TileRect& tile, TileCounters& counters) {
      for (int y = tile.y0; y < tile.y1; ++y) {
        for (int x = tile.x0; x < tile.x1; ++x) state(x, y).reset();
      }
      round(tile, buffers(), counters, [&](int, int, std::size_t) { return initial_; });
    });
  }

  void choose_refining_pixels();
  void refinement_phase(FrameMeter& meter, RenderedFrame& out, Image* map);

 private:
  TileGrid grid() const { return {width_, height_}; }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  ProgressivePixel& state(int x, int y) { return pixels_[index(x, y)]; }
  TileBuffers& buffers() {
    TileBuffers& b = buffers_.local();
    b.points.resize(static_cast<std::size_t>(tile_size) * tile_size * most_);
    return b;
  }
  SamplePoint* points_of(TileBuffers& b, int tx, int ty) const {
    return &b.points[(static_cast<std::size_t>(ty) * tile_size + tx) * most_];
  }

  // One round over a tile: each pixel that `wants` more takes points [have, want) of its own
  // set, and all of them go out together, in packets, in pixel order. Returns how many.
  template <class Wants>
  std::size_t round(const TileRect& tile, TileBuffers& b, TileCounters& counters, Wants&& wants);
  // A pixel's samples of one round, each of filter weight weights[k] (1 where null) and hit
  // hits[k] (null unless the passes need hits), in order.
  void add_samples(std::span<const SampleValue> values, const double* weights,
                   const SampleHit* hits, ProgressivePixel& s) const;

  const ProgressiveRefiner::Config& c_;
  const PacketTracer& tracer_;
  const PixelPassWriter& pass_writer_;
  std::int64_t frame_;
  int width_, height_;
  std::size_t initial_, most_;
  double support_;
  bool plain_mean_;
  double negative_share_;
  bool stops_on_variance_;
  bool per_sample_passes_, hits_;
  PixelStates& pixels_;
  std::vector<char> refine_;
  tbb::enumerable_thread_specific<TileBuffers>& buffers_;
};

template <class Wants>
std::size_t ProgressiveFrame::round(const TileRect& tile, TileBuffers& b, TileCounters& counters,
                                    Wants&& wants) {
  b.film.clear();
  b.weights.clear();
  b.growing.clear();
  // Points first, timed as a whole: a clock reading per pixel costs more than many patterns'
  // points.
  const auto pattern_start = FrameMeter::Clock::now();
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const auto have = static_cast<std::size_t>(state(x, y).count);
      const std::size_t want = wants(x, y, have);
      if (want <= have) continue;
      if (have == 0 || have == initial_) {
        // A pixel's set is generated once per phase: progressive, so its first `initial`
        // points are the prefix of its `most`.
        c_.pattern.generate(pixel_key(c_.settings.seed, frame_, x, y),
                            {points_of(b, x - tile.x0, y - tile.y0), have == 0 ? initial_ : most_});
      }
      b.growing.push_back({x, y, have, want});
    }
  }
  counters.pattern_time += FrameMeter::Clock::now() - pattern_start;
  for (const TileBuffers::Growth& g : b.growing) {
    const SamplePoint* points = points_of(b, g.x - tile.x0, g.y - tile.y0);
    for (std::size_t k = g.have; k < g.want; ++k) {
      const SamplePoint& p = points[k];
      b.film.push_back(film_sample(g.x, g.y, p, support_));
      if (!plain_mean_) {
        b.weights.push_back(
            c_.filter.weight(support_offset(p.x, support_), support_offset(p.y, support_)));
      }
    }
  }
  b.values.resize(b.film.size());
  b.hits.resize(hits_ ? b.film.size() : 0);
  tracer_.trace_all(b.film, b.values, b.hits);
  std::size_t first = 0;
  for (const TileBuffers::Growth& g : b.growing) {
    const std::size_t n = g.want - g.have;
    add_samples({&b.values[first], n}, plain_mean_ ? nullptr : &b.weights[first],
                hits_ ? &b.hits[first] : nullptr, state(g.x, g.y));
    first += n;
  }
  counters.samples += b.film.size();
  return b.film.size();
}

// The running sums are kept in locals over the pixel's run: updated in place, each sample's
// sums would wait on the store of the one before. Same order of additions, same results.
void ProgressiveFrame::add_samples(std::span<const SampleValue> values, const double* weights,
                                   const SampleHit* hits, ProgressivePixel& s) const {
  double sum[3] = {s.sum[0], s.sum[1], s.sum[2]};
  double weight = s.weight;
  LuminanceMoments luminance = s.luminance;
  const bool initial = s.count == 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const SampleValue& v = values[k];
    const double w = weights ? weights[k] : 1.0;
    sum[0] += w * v.color.r;
    sum[1] += w * v.color.g;
    sum[2] += w * v.color.b;
    weight += w;
    if (negative_share_ > 0) s.lobe.add(v.color, w);
    if (stops_on_variance_) luminance.add(v.color);
    if (initial) s.summary.add(v);
    if (per_sample_passes_ && v.object != 0) {
      pass_writer_.add(s.passes, v.object, w, [&] { return hits[k]; });
    }
  }
  std::copy(std::begin(sum), std::end(sum), s.sum);
  s.weight = weight;
  s.luminance = luminance;
  s.count += static_cast<int>(values.size());
}

// A pixel refines when any 3x3 block within a pixel of it has initial samples that disagree:
// two pixels of reach in all. The second pixel matters under motion blur: a trail that covers
// a tenth of each pixel's shutter leaves all 36 initial samples of a 3x3 block agreeing for
// a good share of its pixels, each then wrong by a tenth, an error floor no --max-spp lowers,
// while the 100 samples of a 5x5 block all miss it far more rarely (docs/adaptive.md).
void ProgressiveFrame::choose_refining_pixels() {
  std::vector<char> block_disagrees(pixels_.size());
  refine_.assign(pixels_.size(), 0);
  // Each 3x3 block's summary in two passes of three merges, along rows and then down columns,
  // by strips of rows that each keep the row merges they need to themselves.
  constexpr int strip = 16;
  tbb::enumerable_thread_specific<std::vector<SampleSummary>> rows;
  tbb::parallel_for(0, (height_ + strip - 1) / strip, [&](int s) {
    const int y0 = s * strip, y1 = std::min(height_, y0 + strip);
    const int r0 = std::max(0, y0 - 1), r1 = std::min(height_, y1 + 1);
    std::vector<SampleSummary>& along_rows = rows.local();
    along_rows.assign(static_cast<std::size_t>(r1 - r0) * width_, SampleSummary{});
    for (int y = r0; y < r1; ++y) {
      for (int x = 0; x < width_; ++x) {
        SampleSummary& row = along_rows[static_cast<std::size_t>(y - r0) * width_ + x];
        for (int nx = std::max(0, x - 1); nx <= std::min(width_ - 1, x + 1); ++nx) {
          row.merge(state(nx, y).summary);
        }
      }
    }
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < width_; ++x) {
        SampleSummary around;
        for (int ny = std::max(0, y - 1); ny <= std::min(height_ - 1, y + 1); ++ny) {
          around.merge(along_rows[static_cast<std::size_t>(ny - r0) * width_ + x]);
        }
        block_disagrees[index(x, y)] = around.needs_refinement(c_.adaptive.criteria);
      }
    }
  });
  tbb::parallel_for(0, height_, [&](int y) {
    for (int x = 0; x < width_; ++x) {
      bool any = false;
      for (int ny = std::max(0, y - 1); ny <= std::min(height_ - 1, y + 1); ++ny) {
        for (int nx = std::max(0, x - 1); nx <= std::min(width_ - 1, x + 1); ++nx) {
          any |= block_disagrees[index(nx, ny)] != 0;
        }
      }
      refine_[index(x, y)] = any;
    }
  });
}

// Rounds in which each refining pixel doubles its points, the next ones of the same sequence,
// up to max_spp; then the tile's pixels are final. Only the variance criterion stops a pixel
// sooner. A pixel's own samples agreeing must not: in a motion trail that covers a tenth of a
// pixel's shutter, 16 samples all miss it often enough to leave an error floor no max_spp
// lowers (docs/adaptive.md).
void ProgressiveFrame::refinement_phase(FrameMeter& meter, RenderedFrame& out, Image* map) {
  Image& image = out.beauty;
  const bool any_pass = c_.settings.passes.any();
  const RefinementCriteria& criteria = c_.adaptive.criteria;
  const Color background = c_.geometry.scene().background;
  for_each_tile(grid(), meter, [&](const TileRect& tile, TileCounters& counters) {
    auto wants = [&](int x, int y, std::size_t have) -> std::size_t {
      if (!refine_[index(x, y)] || have >= most_) return 0;
      if (criteria.variance && have >= fewest_for_variance &&
          !(state(x, y).luminance.standard_error() > criteria.variance_threshold)) {
        return 0;
      }
      return std::min(most_, std::max(have + 1, 2 * have));
    };
    TileBuffers& b = buffers();
    while (round(tile, b, counters, wants) > 0) {
    }
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        const ProgressivePixel& s = state(x, y);
        if (negative_share_ > 0) {
          image.at(x, y) =
              guarded_estimate(s.sum, s.weight, s.lobe, negative_share_).value_or(background);
        } else {
          image.at(x, y) = s.weight > 0 ? Color{static_cast<float>(s.sum[0] / s.weight),
                                                static_cast<float>(s.sum[1] / s.weight),
                                                static_cast<float>(s.sum[2] / s.weight)}
                                        : background;
        }
        if (any_pass) {
          const bool positive_only =
              negative_share_ > 0 && takes_positive_lobe(s.weight, s.lobe, negative_share_);
          pass_writer_.write(s.passes, s.weight, s.lobe.weight, positive_only,
                             static_cast<std::size_t>(s.count), index(x, y), out.passes);
        }
        if (map) {
          const float depth = most_ > initial_
                                  ? static_cast<float>(s.count - c_.adaptive.initial_spp) /
                                        static_cast<float>(most_ - initial_)
                                  : 0.0f;
          map->at(x, y) = {depth, depth, depth};
        }
      }
    }
  });
}

}  // namespace

ProgressiveRefiner::ProgressiveRefiner(const SceneGeometry& geometry, const Pattern& pattern,
                                       const PixelFilter& filter, const RenderSettings& settings,
                                       const AdaptiveSettings& adaptive)
    : config_{geometry, pattern, filter, settings, adaptive},
      camera_(geometry.scene().camera, settings.width, settings.height),
      pass_writer_(config_.settings.passes, camera_, geometry.parts(),
                   geometry.scene().frame_duration()) {
  if (!pattern.traits().progressive) {
    throw InputError(
        "--refiner progressive adds points to a pixel's set, which needs a "
        "progressive pattern (best-candidate, halton or sobol); " +
        pattern.name() + " is not: its set changes with the number of points");
  }
  if (adaptive.initial_spp < 1 || adaptive.initial_spp > 5) {
    throw InputError("--initial-spp must be from 1 to 5");
  }
  if (adaptive.max_spp < adaptive.initial_spp) {
    throw InputError("--max-spp must be at least --initial-spp");
  }
  check_point_count(pattern, static_cast<std::size_t>(adaptive.max_spp), "--max-spp");
}

ProgressiveRefiner::~ProgressiveRefiner() = default;

RenderedFrame ProgressiveRefiner::render_frame(std::int64_t frame, FrameStats* stats) const {
  FrameMeter meter;
  const RenderSettings& s = config_.settings;
  const TracedFrame traced(config_.geometry, camera_, s.shutter, frame, meter);
  const auto scratch = scratch_.take();
  ProgressiveFrame work(config_, traced.tracer(), pass_writer_, frame, *scratch);
  RenderedFrame out{.beauty = Image(s.width, s.height),
                    .passes = frame_passes(s.passes, s.width, s.height,
                                           matte_names(config_.geometry.parts()))};
  Image map = config_.adaptive.record_map ? Image(s.width, s.height) : Image();
  work.initial_phase(meter);
  work.choose_refining_pixels();
  work.refinement_phase(meter, out, config_.adaptive.record_map ? &map : nullptr);
  meter.finish(stats);
  if (stats) {
    stats->possible_samples = static_cast<std::uint64_t>(s.width) * s.height *
                              static_cast<std::uint64_t>(config_.adaptive.max_spp);
    stats->refinement_map = std::move(map);
  }
  return out;
}

}  // namespace shutter
