#include "sampling/padded_pattern.h"

#include "sampling/permutation.h"

namespace shutter {

std::size_t PaddedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t placed = spatial_->generate(key, out);
  // Its own stream of the key, independent of whatever the spatial pattern drew.
  SplitMix64 rng(key, 0x9add);
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  thread_local std::vector<std::uint32_t> scratch;
  draws.resize(placed);
  rng.fill(draws);
  shuffled_strata(draws, rng, scratch, &out.data()->t, sizeof(SamplePoint) / sizeof(double));
  return placed;
}

}  // namespace shutter
