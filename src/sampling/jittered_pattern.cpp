#include "sampling/jittered_pattern.h"

#include "core/pcg32.h"
#include "sampling/strata.h"

namespace shutter {

std::size_t JitteredPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const Strata s = balanced_strata(out.size(), dims_);
  Pcg32 rng(key);
  std::size_t i = 0;
  for (std::size_t it = 0; it < s.nt; ++it) {
    for (std::size_t iy = 0; iy < s.ny; ++iy) {
      for (std::size_t ix = 0; ix < s.nx; ++ix) {
        SamplePoint& p = out[i++];
        p.x = (static_cast<double>(ix) + rng.next_double()) / static_cast<double>(s.nx);
        p.y = (static_cast<double>(iy) + rng.next_double()) / static_cast<double>(s.ny);
        p.t = dims_ == 3 ? (static_cast<double>(it) + rng.next_double()) / static_cast<double>(s.nt)
                         : 0.0;
      }
    }
  }
  return out.size();
}

}  // namespace shutter
