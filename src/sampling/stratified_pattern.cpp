#include "sampling/stratified_pattern.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/vector_clones.h"
#include "sampling/draw_fields.h"
#include "sampling/slab_coordinates.h"
#include "sampling/strata.h"

namespace shutter {

namespace {

// Coordinates are counted in units of 2^-22 of a cell: a cell is 2^22 wide, its jitter 2·span
// (span = extent·2^21) starting 2^21 - span from the cell's edge, so a 21-bit field f lands
// (f·span) >> 20 further on. Integers throughout, then one exact conversion and one rounding:
// every machine and vector width gives the same bits, jittered (span = 2^21) gives exactly
// (i + f·2^-21)/n as before, and the regular lattice exactly (i + 1/2)/n.
constexpr int unit_bits = 22;

template <int dims, class CellStarts>
SHUTTER_VECTOR_CLONES void place_in_cells(const CellStarts* starts, const std::uint64_t* draws,
                                          std::uint64_t span, const Strata& s,
                                          std::size_t count, SamplePoint* out) {
  const double sx = slab_scale(s.nx, unit_bits), sy = slab_scale(s.ny, unit_bits),
               st = slab_scale(s.nt, unit_bits);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t d = draws[i];
    out[i].x = slab_coordinate(starts[i].x + ((field(d, 0) * span) >> 20), sx);
    out[i].y = slab_coordinate(starts[i].y + ((field(d, 1) * span) >> 20), sy);
    if constexpr (dims == 3) {
      out[i].t = slab_coordinate(starts[i].t + ((field(d, 2) * span) >> 20), st);
    } else {
      out[i].t = 0;
    }
  }
}

}  // namespace

StratifiedPattern::StratifiedPattern(std::string name, int dims, double extent)
    : BasicPattern(std::move(name), dims, {.needs_count = true}),
      span_(static_cast<std::uint64_t>(std::llround(extent * 0x1.0p21))),
      starts_(1, [this](std::size_t n, std::uint64_t) {
        // Cell i's jitter starts, in x fastest, then y, then t.
        const Strata s = balanced_strata(n, dims_);
        const std::uint64_t offset = (std::uint64_t{1} << 21) - span_;
        std::vector<CellStarts> starts;
        starts.reserve(n);
        for (std::uint64_t it = 0; it < s.nt; ++it) {
          for (std::uint64_t iy = 0; iy < s.ny; ++iy) {
            for (std::uint64_t ix = 0; ix < s.nx; ++ix) {
              starts.push_back({(ix << unit_bits) + offset, (iy << unit_bits) + offset,
                                (it << unit_bits) + offset});
            }
          }
        }
        return starts;
      }) {}

std::size_t StratifiedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t n = out.size();
  // One draw per point, its fields the places within the cell; the regular lattice draws none.
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  draws.resize(n);
  if (span_ > 0) {
    SplitMix64(key).fill(draws);
  } else {
    std::fill(draws.begin(), draws.end(), 0);
  }
  const CellStarts* const starts = starts_.get(n).front().data();
  const Strata s = balanced_strata(n, dims_);
  if (dims_ == 3) {
    place_in_cells<3>(starts, draws.data(), span_, s, n, out.data());
  } else {
    place_in_cells<2>(starts, draws.data(), span_, s, n, out.data());
  }
  return n;
}

}  // namespace shutter
