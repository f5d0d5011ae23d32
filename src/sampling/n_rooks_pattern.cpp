#include "sampling/n_rooks_pattern.h"

#include "sampling/permutation.h"

namespace shutter {

std::size_t NRooksPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  Pcg32 rng(key);
  thread_local std::vector<std::uint32_t> scratch;  // no allocation per pixel
  const std::size_t stride = sizeof(SamplePoint) / sizeof(double);
  shuffled_strata(rng, scratch, out.size(), &out.data()->x, stride);
  shuffled_strata(rng, scratch, out.size(), &out.data()->y, stride);
  if (dims_ == 3) {
    shuffled_strata(rng, scratch, out.size(), &out.data()->t, stride);
  } else {
    for (SamplePoint& p : out) p.t = 0;
  }
  return out.size();
}

}  // namespace shutter
