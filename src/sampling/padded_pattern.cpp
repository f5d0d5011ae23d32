#include "sampling/padded_pattern.h"

namespace shutter {

std::size_t PaddedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t placed = spatial_->generate(key, out);
  // Its own stream of the key, independent of whatever the spatial pattern drew: a place
  // within its time slab per point, then the choice of the slabs' order.
  SplitMix64 rng(key, 0x9add);
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  draws.resize(placed + 1);
  rng.fill(draws);
  shuffles_.strata(draws[placed], {draws.data(), placed}, 0, rng, &out.data()->t,
                   sizeof(SamplePoint) / sizeof(double));
  return placed;
}

}  // namespace shutter
