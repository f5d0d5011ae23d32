#include "render/corner_refiner.h"

#include <tbb/enumerable_thread_specific.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "render/corner_lattice.h"
#include "render/corner_quadrature.h"
#include "render/lattice_cache.h"
#include "render/tile_loop.h"

namespace shutter {

namespace {

// A square of the refinement, in lattice units from its tile's corner.
struct Square {
  int x, y, size, level;

  Square child(int i) const {
    const int half = size / 2;
    return {x + (i & 1) * half, y + (i >> 1) * half, half, level + 1};
  }
};

// One tile's refinement, in the lecture's phases: the initial squares' corners and centres,
// then level by level the squares whose five samples disagree, then the pixel values from the
// same decisions. Samples go to the tracer a phase (or level) at a time, so they form packets.
class CornerTile {
 public:
  CornerTile(const CornerLattice& lattice, const AdaptiveSettings& adaptive,
             const PacketTracer& tracer, LatticeCache& cache, const TileRect& tile)
      : lattice_(lattice),
        adaptive_(adaptive),
        tracer_(tracer),
        cache_(cache),
        tile_(tile),
        units_(lattice.units_per_pixel()),
        origin_x_(static_cast<long>(tile.x0) * units_),
        origin_y_(static_cast<long>(tile.y0) * units_) {
    cache_.reset(TileGrid::tile_size * units_);
  }

  // Initial phase: every pixel's squares at min_level.
  void sample_initial_squares() {
    const int initial_size = units_ >> adaptive_.min_level;
    for (int py = 0; py < height(); ++py) {
      for (int px = 0; px < width(); ++px) {
        for (int sy = 0; sy < units_; sy += initial_size) {
          for (int sx = 0; sx < units_; sx += initial_size) {
            active_.push_back(
                {px * units_ + sx, py * units_ + sy, initial_size, adaptive_.min_level});
            request_square(active_.back());
          }
        }
      }
    }
    trace_pending();
  }

  // Refinement phase: the four children of every disagreeing square, a level at a time.
  void refine() {
    std::vector<Square> next;
    for (int level = adaptive_.min_level; level < adaptive_.max_level; ++level) {
      next.clear();
      for (const Square& s : active_) {
        if (!disagree(s)) continue;
        for (int i = 0; i < 4; ++i) {
          next.push_back(s.child(i));
          request_square(next.back());
        }
      }
      trace_pending();
      std::swap(active_, next);
    }
  }

  // Reconstruction: each pixel's value, and in `map` (when non-null) how deep it went.
  void reconstruct(Image& image, Image* map) const {
    const int max_level = adaptive_.max_level;
    for (int py = 0; py < height(); ++py) {
      for (int px = 0; px < width(); ++px) {
        int depth = 0;
        image.at(tile_.x0 + px, tile_.y0 + py) =
            value({px * units_, py * units_, units_, 0}, depth);
        if (map) {
          const float shade = max_level > 0 ? static_cast<float>(depth) / max_level : 0.0f;
          map->at(tile_.x0 + px, tile_.y0 + py) = {shade, shade, shade};
        }
      }
    }
  }

  std::uint64_t traced() const { return traced_; }
  // What refining every square to max_level would trace: all corners and centres.
  std::uint64_t possible() const {
    const std::uint64_t side = std::uint64_t{1} << adaptive_.max_level;
    const auto w = static_cast<std::uint64_t>(width()), h = static_cast<std::uint64_t>(height());
    return (w * side + 1) * (h * side + 1) + w * h * side * side;
  }

 private:
  int width() const { return tile_.x1 - tile_.x0; }
  int height() const { return tile_.y1 - tile_.y0; }

  void request(int x, int y) {
    if (!cache_.claim(x, y)) return;
    pending_.push_back(lattice_.at(origin_x_ + x, origin_y_ + y));
    pending_at_.emplace_back(x, y);
  }
  void request_square(const Square& s) {
    request(s.x, s.y);
    request(s.x + s.size, s.y);
    request(s.x, s.y + s.size);
    request(s.x + s.size, s.y + s.size);
    request(s.x + s.size / 2, s.y + s.size / 2);
  }
  void trace_pending() {
    values_.resize(pending_.size());
    tracer_.trace_all(pending_, values_);
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      cache_.at(pending_at_[i].first, pending_at_[i].second) = values_[i];
    }
    traced_ += pending_.size();
    pending_.clear();
    pending_at_.clear();
  }

  std::array<SampleValue, 5> corners_and_centre(const Square& s) const {
    return {cache_.at(s.x, s.y), cache_.at(s.x + s.size, s.y), cache_.at(s.x, s.y + s.size),
            cache_.at(s.x + s.size, s.y + s.size), cache_.at(s.x + s.size / 2, s.y + s.size / 2)};
  }
  bool disagree(const Square& s) const {
    return needs_refinement(adaptive_.criteria, corners_and_centre(s));
  }

  // The same decisions as the refinement, from the same samples.
  Color value(const Square& s, int& depth) const {
    const int max_level = adaptive_.max_level;
    if (s.level < adaptive_.min_level || (s.level < max_level && disagree(s))) {
      double r = 0, g = 0, b = 0;
      for (int i = 0; i < 4; ++i) {
        const Color c = value(s.child(i), depth);
        r += c.r, g += c.g, b += c.b;
      }
      return {static_cast<float>(r / 4), static_cast<float>(g / 4), static_cast<float>(b / 4)};
    }
    depth = std::max(depth, s.level);
    const auto f = corners_and_centre(s);
    const Color &a = f[0].color, &b = f[1].color, &c = f[2].color, &d = f[3].color, &e = f[4].color;
    return s.level == max_level && disagree(s) ? split_square_value(a, b, c, d, e)
                                               : square_value(a, b, c, d, e);
  }

  const CornerLattice& lattice_;
  const AdaptiveSettings& adaptive_;
  const PacketTracer& tracer_;
  LatticeCache& cache_;
  TileRect tile_;
  int units_;
  long origin_x_, origin_y_;
  std::vector<Square> active_;
  std::vector<FilmSample> pending_;
  std::vector<std::pair<int, int>> pending_at_;
  std::vector<SampleValue> values_;
  std::uint64_t traced_ = 0;
};

}  // namespace

CornerRefiner::CornerRefiner(const SceneGeometry& geometry, const RenderSettings& settings,
                             const AdaptiveSettings& adaptive)
    : geometry_(geometry),
      settings_(settings),
      adaptive_(adaptive),
      camera_(geometry.scene().camera, settings.width, settings.height) {
  if (adaptive.max_level < 0 || adaptive.max_level > max_refinement_level) {
    throw InputError("--max-level must be from 0 to " + std::to_string(max_refinement_level));
  }
  if (adaptive.min_level < 0 || adaptive.min_level > adaptive.max_level) {
    throw InputError("--min-level must be from 0 to --max-level");
  }
}

RenderedFrame CornerRefiner::render_frame(std::int64_t frame, FrameStats* stats) const {
  FrameMeter meter;
  const TracedFrame traced(geometry_, camera_, settings_.shutter, frame, meter);
  const CornerLattice lattice(adaptive_, settings_.seed, frame);
  Image image(settings_.width, settings_.height);
  Image map = adaptive_.record_map ? Image(settings_.width, settings_.height) : Image();
  tbb::enumerable_thread_specific<LatticeCache> caches;
  for_each_tile(TileGrid(settings_.width, settings_.height), meter,
                [&](const TileRect& rect, TileCounters& counters) {
                  CornerTile tile(lattice, adaptive_, traced.tracer(), caches.local(), rect);
                  tile.sample_initial_squares();
                  tile.refine();
                  tile.reconstruct(image, adaptive_.record_map ? &map : nullptr);
                  counters.samples = tile.traced();
                  counters.possible_samples = tile.possible();
                });
  meter.finish(stats);
  if (stats) stats->refinement_map = std::move(map);
  return {std::move(image), {}};
}

}  // namespace shutter
