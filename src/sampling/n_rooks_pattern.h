#pragma once

#include "sampling/pattern.h"

namespace shutter {

// N-rooks ("uncorrelated jitter"): a random permutation of the jittered diagonal, so each of the
// n rows and n columns (and, in 3D, n time slabs) holds exactly one point: a Latin hypercube.
class NRooksPattern final : public BasicPattern {
 public:
  explicit NRooksPattern(int dims) : BasicPattern("n-rooks", dims, {.needs_count = true}) {}
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;
};

}  // namespace shutter
