#pragma once

#include "sampling/pattern.h"
#include "sampling/slab_shuffles.h"

namespace shutter {

// N-rooks ("uncorrelated jitter"): a random permutation of the jittered diagonal, so each of the
// n rows and n columns (and, in 3D, n time slabs) holds exactly one point: a Latin hypercube.
// Per pixel, its own places within the slabs and pooled orders of y and t (SlabShuffles).
class NRooksPattern final : public BasicPattern {
 public:
  explicit NRooksPattern(int dims) : BasicPattern("n-rooks", dims, {.needs_count = true}) {}
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  SlabShuffles shuffles_;
};

}  // namespace shutter
