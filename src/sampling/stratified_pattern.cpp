#include "sampling/stratified_pattern.h"

#include <algorithm>
#include <vector>

#include "sampling/draw_fields.h"
#include "sampling/strata.h"

namespace shutter {

std::size_t StratifiedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const Strata s = balanced_strata(out.size(), dims_);
  // One draw per point, its fields the offsets within the cell; the regular lattice draws none.
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  draws.resize(out.size());
  if (extent_ > 0) {
    SplitMix64(key).fill(draws);
  } else {
    std::fill(draws.begin(), draws.end(), 0);
  }
  // A field's offset from the cell centre: (u - 1/2)·extent, so 0 when extent is 0.
  const double scale = extent_ * 0x1.0p-21, centre = 0.5 - 0.5 * extent_;
  const double ix_scale = 1.0 / s.nx, iy_scale = 1.0 / s.ny, it_scale = 1.0 / s.nt;
  // Cell indices counted in doubles (exact): converting a size_t to a double is a branch.
  std::size_t i = 0;
  double ct = centre;
  for (std::size_t it = 0; it < s.nt; ++it, ct += 1) {
    double cy = centre;
    for (std::size_t iy = 0; iy < s.ny; ++iy, cy += 1) {
      double cx = centre;
      for (std::size_t ix = 0; ix < s.nx; ++ix, ++i, cx += 1) {
        const std::uint64_t d = draws[i];
        out[i] = {(cx + field(d, 0) * scale) * ix_scale, (cy + field(d, 1) * scale) * iy_scale,
                  dims_ == 3 ? (ct + field(d, 2) * scale) * it_scale : 0.0};
      }
    }
  }
  return out.size();
}

}  // namespace shutter
