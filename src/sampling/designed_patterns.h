#pragma once

#include "sampling/pattern.h"
#include "sampling/precomputed_sets.h"
#include "sampling/randomization.h"

namespace shutter {

// Patterns whose sets are expensive to design, so they are built once per size (a pool of
// eight, by fixed seeds) and reused per pixel with a random toroidal shift.

// Poisson disk by dart throwing: no two points closer than d = relative_radius · 2 r_max(n)
// (point_set_designs.h), toroidal, time scaled by time_scale in 3D. A density it cannot reach
// within 1000 + 1000·n attempts leaves the set short: generate() returns how many it placed.
class PoissonDiskPattern final : public BasicPattern {
 public:
  PoissonDiskPattern(int dims, double relative_radius, double time_scale, Randomization r);
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  Randomization randomization_;
  PrecomputedSets<SamplePoint> sets_;
};

// Mitchell's best candidate with quality factor q: progressive, so a pixel may take any prefix.
class BestCandidatePattern final : public BasicPattern {
 public:
  BestCandidatePattern(int dims, int quality, Randomization r);
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  Randomization randomization_;
  PrecomputedSets<SamplePoint> sets_;
};

}  // namespace shutter
