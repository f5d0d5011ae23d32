#include "sampling/stratified_pattern.h"

#include "core/pcg32.h"
#include "sampling/strata.h"

namespace shutter {

std::size_t StratifiedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const Strata s = balanced_strata(out.size(), dims_);
  Pcg32 rng(key);
  auto coordinate = [&](std::size_t cell, double inverse_cells) {
    const double offset = extent_ > 0 ? (rng.next_double() - 0.5) * extent_ : 0.0;
    return (static_cast<double>(cell) + 0.5 + offset) * inverse_cells;
  };
  const double ix_scale = 1.0 / s.nx, iy_scale = 1.0 / s.ny, it_scale = 1.0 / s.nt;
  std::size_t i = 0;
  for (std::size_t it = 0; it < s.nt; ++it) {
    for (std::size_t iy = 0; iy < s.ny; ++iy) {
      for (std::size_t ix = 0; ix < s.nx; ++ix) {
        SamplePoint& p = out[i++];
        p.x = coordinate(ix, ix_scale);
        p.y = coordinate(iy, iy_scale);
        p.t = dims_ == 3 ? coordinate(it, it_scale) : 0.0;
      }
    }
  }
  return out.size();
}

}  // namespace shutter
