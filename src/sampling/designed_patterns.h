#pragma once

#include "sampling/pattern.h"
#include "sampling/precomputed_sets.h"
#include "sampling/randomization.h"

namespace shutter {

inline constexpr std::size_t poisson_disk_max_points = 65536;
inline constexpr double best_candidate_max_work = 10.0 * 1024 * 1024;  // q·n²
std::size_t best_candidate_max_points(int quality);

// Patterns whose sets are expensive to design, so they are built once per size (a pool of
// eight, by fixed seeds) and reused per pixel with a random toroidal shift. Their design time
// grows faster than n, so each caps n (PatternTraits::max_points).

// Poisson disk by dart throwing: no two points closer than d = relative_radius · 2 r_max(n)
// (point_set_designs.h), toroidal, time scaled by time_scale in 3D. A density it cannot reach
// within 1000 + 1000·n attempts leaves the set short: generate() returns how many it placed.
// The attempts grow faster than n as the torus fills: at most poisson_disk_max_points.
class PoissonDiskPattern final : public BasicPattern {
 public:
  PoissonDiskPattern(int dims, double relative_radius, double time_scale, Randomization r);
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  Randomization randomization_;
  PrecomputedSets<SamplePoint> sets_;
};

// Mitchell's best candidate with quality factor q: progressive, so a pixel may take any prefix.
// Its k-th point weighs k·q candidates, q·n²/2 in all: n is capped where that passes
// best_candidate_max_work.
class BestCandidatePattern final : public BasicPattern {
 public:
  BestCandidatePattern(int dims, int quality, Randomization r);
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  Randomization randomization_;
  PrecomputedSets<SamplePoint> sets_;
};

}  // namespace shutter
