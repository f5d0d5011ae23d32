#include "sampling/n_rooks_pattern.h"

#include "sampling/permutation.h"

namespace shutter {

std::size_t NRooksPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t n = out.size();
  SplitMix64 rng(key);
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  thread_local std::vector<std::uint32_t> scratch;
  draws.resize(dims_ == 3 ? 2 * n : n);
  rng.fill(draws);
  const std::span<const std::uint64_t> first(draws.data(), n);
  const std::size_t stride = sizeof(SamplePoint) / sizeof(double);
  // Slab i of x holds point i: relabelling the points by their x slab leaves the set the same,
  // so only y and t need a permutation. x's place in its slab is the first draws' spare field.
  const double scale = slab_scale(n);
  for (std::size_t i = 0; i < n; ++i) out[i].x = slab_coordinate(slab_place(i, field(first[i], 2)), scale);
  shuffled_strata(first, rng, scratch, &out.data()->y, stride);
  if (dims_ == 3) {
    shuffled_strata({draws.data() + n, n}, rng, scratch, &out.data()->t, stride);
  } else {
    for (SamplePoint& p : out) p.t = 0;
  }
  return out.size();
}

}  // namespace shutter
