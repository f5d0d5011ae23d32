#include "sampling/stratified_pattern.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/vector_clones.h"
#include "sampling/draw_fields.h"
#include "sampling/point_lanes.h"
#include "sampling/slab_coordinates.h"
#include "sampling/space_time.h"
#include "sampling/strata.h"

namespace shutter {

namespace {

// Coordinates are counted in units of 2^-22 of a cell: a cell is 2^22 wide, its jitter 2·span
// (span = extent·2^21) starting 2^21 - span from the cell's edge, so a 21-bit field f lands
// (f·span) >> 20 further on. Integers throughout, then one exact conversion and one rounding:
// every machine and vector width gives the same bits, jittered (span = 2^21) gives exactly
// (i + f·2^-21)/n as before, and the regular lattice exactly (i + 1/2)/n.
constexpr int unit_bits = 22;

// The points of `pixels` pixels of `count` points each, from one draw per point. starts holds
// each cell's x starts, then its y starts, then (3D) its t starts.
template <int dims>
SHUTTER_VECTOR_CLONES void place_in_cells(const std::uint64_t* starts, const std::uint64_t* draws,
                                          std::uint64_t span, const Strata& s, std::size_t count,
                                          std::size_t pixels, SamplePoint* out) {
  const double sx = slab_scale(s.nx, unit_bits), sy = slab_scale(s.ny, unit_bits),
               st = slab_scale(s.nt, unit_bits);
  const std::uint64_t *x_starts = starts, *y_starts = starts + count,
                      *t_starts = starts + 2 * count;
  for (std::size_t p = 0; p < pixels; ++p, draws += count, out += count) {
    std::size_t i = 0;
    for (; i + 8 <= count; i += 8) {
      const EightWords d = load_eight(draws + i);
      const EightWords px = load_eight(x_starts + i) + ((lane_fields(d, 0) * span) >> 20);
      const EightWords py = load_eight(y_starts + i) + ((lane_fields(d, 1) * span) >> 20);
      EightDoubles t = {};
      if constexpr (dims == 3) {
        t = lane_coordinates<EightDoubles>(
            load_eight(t_starts + i) + ((lane_fields(d, 2) * span) >> 20), st);
      }
      store_eight(lane_coordinates<EightDoubles>(px, sx), lane_coordinates<EightDoubles>(py, sy), t,
                  out + i);
    }
    for (; i < count; ++i) {
      const std::uint64_t d = draws[i];
      out[i].x = slab_coordinate(x_starts[i] + ((field(d, 0) * span) >> 20), sx);
      out[i].y = slab_coordinate(y_starts[i] + ((field(d, 1) * span) >> 20), sy);
      out[i].t = dims == 3 ? slab_coordinate(t_starts[i] + ((field(d, 2) * span) >> 20), st) : 0;
    }
  }
}

// Cell i's jitter starts, cells in x fastest, then y, then t: every x, then every y, then t.
std::vector<std::uint64_t> cell_starts(const Strata& s, int dims, std::uint64_t span) {
  const std::size_t n = s.count();
  const std::uint64_t offset = (std::uint64_t{1} << 21) - span;
  std::vector<std::uint64_t> starts(static_cast<std::size_t>(dims) * n);
  std::size_t i = 0;
  for (std::uint64_t it = 0; it < s.nt; ++it) {
    for (std::uint64_t iy = 0; iy < s.ny; ++iy) {
      for (std::uint64_t ix = 0; ix < s.nx; ++ix, ++i) {
        starts[i] = (ix << unit_bits) + offset;
        starts[n + i] = (iy << unit_bits) + offset;
        if (dims == 3) starts[2 * n + i] = (it << unit_bits) + offset;
      }
    }
  }
  return starts;
}

// One draw per point, its fields the places within the cell; the regular lattice draws none.
// Per thread, so that no call allocates once the thread has seen the size.
const std::uint64_t* draws_for(std::span<const std::uint64_t> keys, std::size_t n,
                               std::uint64_t span) {
  thread_local std::vector<std::uint64_t> draws;
  draws.resize(keys.size() * n);
  if (span > 0) {
    SplitMix64::fill_each(keys, n, draws.data());
  } else {
    std::fill(draws.begin(), draws.end(), 0);
  }
  return draws.data();
}

}  // namespace

StratifiedPattern::StratifiedPattern(std::string name, int dims, double extent)
    : BasicPattern(std::move(name), dims, {.needs_count = true, .shapes_to_motion = dims == 3}),
      span_(static_cast<std::uint64_t>(std::llround(extent * 0x1.0p21))),
      starts_(1, [this](std::size_t n, std::uint64_t) {
        return cell_starts(balanced_strata(n, dims_), dims_, span_);
      }) {}

namespace {

// The cell starts of shaped strata. A frame's pixels take a few shapes between them: each
// shape's starts are kept per thread, the most recent first, a handful at most.
const std::uint64_t* shaped_starts(const Strata& s, std::uint64_t span) {
  struct Shaped {
    Strata strata;
    std::uint64_t span;
    std::vector<std::uint64_t> starts;
  };
  thread_local std::vector<Shaped> kept;
  auto it = std::ranges::find_if(kept, [&](const Shaped& k) {
    return k.strata.nx == s.nx && k.strata.ny == s.ny && k.strata.nt == s.nt && k.span == span;
  });
  if (it == kept.end()) {
    if (kept.size() == 8) kept.pop_back();
    kept.insert(kept.begin(), Shaped{s, span, cell_starts(s, 3, span)});
    it = kept.begin();
  }
  return it->starts.data();
}

}  // namespace

void StratifiedPattern::generate_shaped_pixels(std::span<const std::uint64_t> keys,
                                               const PixelMotion& motion,
                                               std::span<SamplePoint> out,
                                               std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  if (dims_ != 3) return generate_pixels(keys, out, placed);
  const std::size_t n = out.size() / keys.size();
  const Strata s = motion_strata(n, motion);
  place_in_cells<3>(shaped_starts(s, span_), draws_for(keys, n, span_), span_, s, n, keys.size(),
                    out.data());
  std::fill(placed.begin(), placed.end(), n);
}

std::size_t StratifiedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  std::size_t placed;
  generate_pixels({&key, 1}, out, {&placed, 1});
  return placed;
}

void StratifiedPattern::generate_pixels(std::span<const std::uint64_t> keys,
                                        std::span<SamplePoint> out,
                                        std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  const std::size_t n = out.size() / keys.size();
  const std::uint64_t* const draws = draws_for(keys, n, span_);
  const std::uint64_t* const starts = starts_.get(n).front().data();
  const Strata s = balanced_strata(n, dims_);
  if (dims_ == 3) {
    place_in_cells<3>(starts, draws, span_, s, n, keys.size(), out.data());
  } else {
    place_in_cells<2>(starts, draws, span_, s, n, keys.size(), out.data());
  }
  std::fill(placed.begin(), placed.end(), n);
}

}  // namespace shutter
