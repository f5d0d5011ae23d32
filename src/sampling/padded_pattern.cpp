#include "sampling/padded_pattern.h"

#include "core/hash.h"
#include "sampling/permutation.h"

namespace shutter {

std::size_t PaddedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t placed = spatial_->generate(key, out);
  Pcg32 rng(hash_combine(key, 0x7173), 0x9add);
  thread_local std::vector<std::uint32_t> scratch;  // no allocation per pixel
  shuffled_strata(rng, scratch, placed, &out.data()->t, sizeof(SamplePoint) / sizeof(double));
  return placed;
}

}  // namespace shutter
