#include "sampling/randomization.h"

#include "core/split_mix64.h"

namespace shutter {

namespace {
// Both terms are in [0, 1), so subtracting the sum's integer part wraps it exactly (Sterbenz),
// and a sum that rounds up to 1 wraps to 0. Truncation, not a comparison: GCC turns the
// comparison into a branch that the sum's coin-flip outcome mispredicts half the time, while
// the truncation to int vectorises.
double wrap(double v) {
  return v - static_cast<double>(static_cast<int>(v));
}
}  // namespace

void toroidal_shift(std::uint64_t key, int dims, std::span<const SamplePoint> in,
                    std::span<SamplePoint> out) {
  SplitMix64 rng(key, 0x5eed);
  const double sx = rng.next_double(), sy = rng.next_double();
  const double st = dims == 3 ? rng.next_double() : 0.0;
  const SamplePoint* __restrict from = in.data();
  SamplePoint* __restrict to = out.data();
  for (std::size_t i = 0; i < in.size(); ++i) {
    to[i] = {wrap(from[i].x + sx), wrap(from[i].y + sy), wrap(from[i].t + st)};
  }
}

}  // namespace shutter
