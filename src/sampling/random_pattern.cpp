#include "sampling/random_pattern.h"

#include "core/pcg32.h"

namespace shutter {

std::size_t RandomPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  Pcg32 rng(key);
  for (SamplePoint& p : out) {
    p.x = rng.next_double();
    p.y = rng.next_double();
    p.t = dims_ == 3 ? rng.next_double() : 0.0;
  }
  return out.size();
}

}  // namespace shutter
