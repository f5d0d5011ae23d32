#include "render/corner_refiner.h"

#include <algorithm>
#include <array>
#include <bit>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "render/corner_lattice.h"
#include "render/corner_quadrature.h"
#include "render/pixel_motion_field.h"
#include "render/slot_cycle.h"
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
  CornerTile(const CornerLattice& lattice, const AdaptiveSettings& adaptive, int slots,
             const PacketTracer& tracer, LatticeCache& cache, const TileRect& tile)
      : lattice_(lattice),
        adaptive_(adaptive),
        cycle_(slots),
        initial_instants_(std::min(2, slots)),
        tracer_(tracer),
        cache_(cache),
        tile_(tile),
        units_(lattice.units_per_pixel()),
        origin_x_(static_cast<long>(tile.x0) * units_),
        origin_y_(static_cast<long>(tile.y0) * units_) {
    cache_.reset(TileGrid::tile_size * units_, cycle_, adaptive.criteria);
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
    refine_in_time(active_);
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
      refine_in_time(next);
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
  // What refining every square to max_level, every point to max_instants, would trace.
  std::uint64_t possible() const {
    const std::uint64_t side = std::uint64_t{1} << adaptive_.max_level;
    const auto w = static_cast<std::uint64_t>(width()), h = static_cast<std::uint64_t>(height());
    return ((w * side + 1) * (h * side + 1) + w * h * side * side) *
           static_cast<std::uint64_t>(cycle_.slots());
  }

 private:
  int width() const { return tile_.x1 - tile_.x0; }
  int height() const { return tile_.y1 - tile_.y0; }

  void request(int x, int y) {
    if (!cache_.claim(x, y)) return;
    LatticePoint& p = cache_.at(x, y);
    p = {};
    const FilmSample at = lattice_.at(origin_x_ + x, origin_y_ + y);
    const PointPlace where{at.x, at.y, at.u};
    request_slot(where, x, y, 0);
    if (initial_instants_ == 2) request_slot(where, x, y, cycle_.middle(0, cycle_.slots()));
    p.queued = static_cast<std::uint16_t>(initial_instants_);
  }
  void request_slot(const PointPlace& where, int x, int y, std::uint32_t slot) {
    pending_.push_back({where.x, where.y, cycle_.time(where.first_time, slot)});
    pending_at_.push_back({x, y, where.first_time, slot});
  }
  void request_square(const Square& s) {
    for (const auto& [x, y] : points_of(s)) request(x, y);
  }
  void trace_pending() {
    values_.resize(pending_.size());
    tracer_.trace_all(pending_, values_);
    // A point's instants are queued together, and go to it as one run.
    for (std::size_t i = 0; i < pending_.size();) {
      const PendingInstant& at = pending_at_[i];
      std::size_t end = i + 1;
      while (end < pending_.size() && pending_at_[end].x == at.x && pending_at_[end].y == at.y) {
        ++end;
      }
      slots_.clear();
      for (std::size_t k = i; k < end; ++k) slots_.push_back(pending_at_[k].slot);
      LatticePoint& p = cache_.at(at.x, at.y);
      cache_.add(p, {&values_[i], end - i}, slots_, {pending_[i].x, pending_[i].y, at.first_time});
      i = end;
    }
    traced_ += pending_.size();
    pending_.clear();
    pending_at_.clear();
  }

  // The refinement in time, as the lecture's in space: a point's gap between two instants
  // whose samples differ gets the instant half way, down to one slot; and so does any gap of
  // it over a part of the shutter where a point of its square found a change to the slot,
  // since neighbours see the same motion a little earlier or later: a point whose two instants
  // both missed a thin trail that its neighbours met finds it with them. Found to the slot,
  // not merely seen between two instants, so that a neighbour's wide first doubt costs it
  // nothing. A point's value is then the trapezoid rule's integral round its cycle, which the
  // spatial decisions compare. A square is judged again only once one of its points has more
  // instants.
  void refine_in_time(const std::vector<Square>& squares) {
    if (initial_instants_ < 2) return;
    judged_at_.assign(squares.size(), ~0u);
    for (;;) {
      for (std::size_t i = 0; i < squares.size(); ++i) {
        std::uint32_t instants = 0;
        for (const auto& [x, y] : points_of(squares[i])) instants += cache_.at(x, y).traced;
        if (instants == judged_at_[i]) continue;
        judged_at_[i] = instants;
        request_bisections(squares[i]);
      }
      if (pending_.empty()) return;
      trace_pending();
    }
  }
  void request_bisections(const Square& s) {
    const auto points = points_of(s);
    std::array<std::uint64_t, 5> changed{};
    bool differing = false;
    for (int k = 0; k < 5; ++k) {
      const LatticePoint& p = cache_.at(points[k].first, points[k].second);
      if (p.more == LatticePoint::one_instant) continue;
      changed[k] = cache_.instants(p).changed_parts;
      differing |= cache_.instants(p).differs != 0;
    }
    if (!differing) return;
    for (int k = 0; k < 5; ++k) {
      const auto [x, y] = points[k];
      LatticePoint& p = cache_.at(x, y);
      // Once a round: a point shared by several squares is bisected by the first.
      if (p.more == LatticePoint::one_instant || p.queued != p.traced) continue;
      // Where the others found a change: its own are its differing gaps.
      std::uint64_t others = 0;
      for (int o = 0; o < 5; ++o) others |= o == k ? 0 : changed[o];
      const PointInstants& in = cache_.instants(p);
      const std::uint64_t open = cycle_.open_starts(in.filled);
      std::uint64_t halve = open & in.differs;
      if (others != 0 && (open & ~halve) != 0) {
        halve |= open & cycle_.starts_meeting(in.filled,
                                              cycle_.slots_meeting(in.place.first_time, others));
      }
      int added = 0;
      for (; halve; halve &= halve - 1) {
        const auto slot = static_cast<std::uint32_t>(std::countr_zero(halve));
        const std::uint32_t gap = cycle_.gap(slot, cycle_.next(in.filled, slot));
        request_slot(in.place, x, y, cycle_.middle(slot, gap));
        ++added;
      }
      p.queued = static_cast<std::uint16_t>(p.queued + added);
    }
  }

  static std::array<std::pair<int, int>, 5> points_of(const Square& s) {
    return {{{s.x, s.y},
             {s.x + s.size, s.y},
             {s.x, s.y + s.size},
             {s.x + s.size, s.y + s.size},
             {s.x + s.size / 2, s.y + s.size / 2}}};
  }
  std::array<const LatticePoint*, 5> corners_and_centre(const Square& s) const {
    std::array<const LatticePoint*, 5> points;
    const auto at = points_of(s);
    for (int i = 0; i < 5; ++i) points[i] = &cache_.at(at[i].first, at[i].second);
    return points;
  }
  // The spatial decision, on the points' time-integrated values: their means by contrast (and
  // variance), their id sets by the id criteria. With one instant a point, these are the
  // lecture's criteria on the five samples.
  bool disagree(const Square& s) const {
    const auto points = corners_and_centre(s);
    const RefinementCriteria& c = adaptive_.criteria;
    if (std::all_of(points.begin(), points.end(),
                    [](const LatticePoint* p) { return p->more == LatticePoint::one_instant; })) {
      // Sets of one id each: the criteria on the five samples themselves, as fast as ever.
      SampleSummary samples;
      for (const LatticePoint* p : points) samples.add(p->first);
      return samples.needs_refinement(c);
    }
    auto differ = [&](IdSet PointInstants::*kind, std::uint32_t SampleValue::*id) {
      const IdSet first = cache_.ids(*points[0], kind, id);
      for (const LatticePoint* p : points) {
        if (!(cache_.ids(*p, kind, id) == first)) return true;
      }
      return false;
    };
    if ((c.object && differ(&PointInstants::objects, &SampleValue::object)) ||
        (c.signature && differ(&PointInstants::signatures, &SampleValue::signature)) ||
        (c.trace_hash && differ(&PointInstants::trace_hashes, &SampleValue::trace_hash))) {
      return true;
    }
    SampleSummary means;
    for (const LatticePoint* p : points) means.add({.color = cache_.mean(*p)});
    return means.needs_refinement(c);
  }

  // Whether the refinement split the square: the centre of a square's child is a point of
  // that child alone (and a corner of its descendants), so it was sampled exactly then.
  // Asking the criteria again would not do: a point shared with a neighbour that refined
  // later has taken more instants since, and may have changed their answer.
  bool was_split(const Square& s) const {
    const Square child = s.child(0);
    return cache_.claimed(child.x + child.size / 2, child.y + child.size / 2);
  }

  // The refinement's decisions, and the same criteria at the deepest level.
  Color value(const Square& s, int& depth) const {
    const int max_level = adaptive_.max_level;
    if (s.level < max_level && was_split(s)) {
      double r = 0, g = 0, b = 0;
      for (int i = 0; i < 4; ++i) {
        const Color c = value(s.child(i), depth);
        r += c.r, g += c.g, b += c.b;
      }
      return {static_cast<float>(r / 4), static_cast<float>(g / 4), static_cast<float>(b / 4)};
    }
    depth = std::max(depth, s.level);
    const auto f = corners_and_centre(s);
    const Color a = cache_.mean(*f[0]), b = cache_.mean(*f[1]), c = cache_.mean(*f[2]),
                d = cache_.mean(*f[3]), e = cache_.mean(*f[4]);
    return s.level == max_level && disagree(s) ? split_square_value(a, b, c, d, e)
                                               : square_value(a, b, c, d, e);
  }

  const CornerLattice& lattice_;
  const AdaptiveSettings& adaptive_;
  SlotCycle cycle_;
  int initial_instants_;
  const PacketTracer& tracer_;
  LatticeCache& cache_;
  TileRect tile_;
  int units_;
  long origin_x_, origin_y_;
  std::vector<Square> active_;
  std::vector<FilmSample> pending_;
  // Which point each pending instant is of, that point's slot 0's time, and the slot.
  struct PendingInstant {
    int x, y;
    double first_time;
    std::uint32_t slot;
  };
  std::vector<PendingInstant> pending_at_;
  std::vector<SampleValue> values_;
  std::vector<std::uint32_t> slots_;      // one run's, for the cache
  std::vector<std::uint32_t> judged_at_;  // a square's points' instants when it was last judged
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
  if (adaptive.max_instants < 1 || adaptive.max_instants > max_point_instants ||
      (adaptive.max_instants & (adaptive.max_instants - 1)) != 0) {
    throw InputError("--max-instants must be a power of two from 1 to " +
                     std::to_string(max_point_instants));
  }
}

RenderedFrame CornerRefiner::render_frame(std::int64_t frame, FrameStats* stats) const {
  FrameMeter meter;
  // Lattice positions lie on pixel corners, as meshes' edges often do.
  const TracedFrame traced(geometry_, camera_, settings_.shutter, frame, meter,
                           Traversal::Watertight);
  const CornerLattice lattice(adaptive_, settings_.seed, frame);
  // An instant is an instant however often it is looked at, and so is a tile where nothing
  // moves during the exposure (from the scene's closed-form motion, as for motion-shaped
  // patterns): one instant a point there is exact in time.
  const bool open = !settings_.shutter.instantaneous();
  std::optional<PixelMotionField> motion;
  if (open) motion.emplace(geometry_.scene(), camera_, traced.exposure(), box_radius);
  const auto max_instants = [&](const TileRect& rect) {
    const int side = std::max(rect.x1 - rect.x0, rect.y1 - rect.y0);
    return open && !motion->at(rect.x0, rect.y0, side).still() ? adaptive_.max_instants : 1;
  };
  Image image(settings_.width, settings_.height);
  Image map = adaptive_.record_map ? Image(settings_.width, settings_.height) : Image();
  for_each_tile(TileGrid(settings_.width, settings_.height), meter,
                [&](const TileRect& rect, TileCounters& counters) {
                  CornerTile tile(lattice, adaptive_, max_instants(rect), traced.tracer(),
                                  caches_.local(), rect);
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
