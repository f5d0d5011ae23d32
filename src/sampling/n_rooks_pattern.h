#pragma once

#include "sampling/pattern.h"

namespace shutter {

// N-rooks ("uncorrelated jitter"): a random permutation of the jittered diagonal, so each of the
// n rows and n columns (and, in 3D, n time slabs) holds exactly one point: a Latin hypercube.
class NRooksPattern final : public Pattern {
 public:
  explicit NRooksPattern(int dims) : dims_(dims) {}

  std::string name() const override { return "n-rooks"; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return {.needs_count = true}; }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  int dims_;
};

}  // namespace shutter
