#include "sampling/randomization.h"

#include "core/pcg32.h"

namespace shutter {

namespace {
// Truncation rather than a comparison: the sum exceeds 1 half the time, and a branch on it
// would be mispredicted as often. A sum that rounds to exactly 1 wraps to 0.
double wrap(double v) {
  v -= static_cast<double>(static_cast<long long>(v));
  return v >= 1.0 ? 0.0 : v;
}
}  // namespace

void toroidal_shift(std::uint64_t key, int dims, std::span<SamplePoint> points) {
  Pcg32 rng(key, 0x5eed);
  const double sx = rng.next_double(), sy = rng.next_double();
  const double st = dims == 3 ? rng.next_double() : 0.0;
  for (SamplePoint& p : points) {
    p.x = wrap(p.x + sx);
    p.y = wrap(p.y + sy);
    p.t = wrap(p.t + st);
  }
}

}  // namespace shutter
