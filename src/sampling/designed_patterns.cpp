#include "sampling/designed_patterns.h"

#include "sampling/point_set_designs.h"

namespace shutter {

namespace {
constexpr std::size_t pool_size = 8;
}

PoissonDiskPattern::PoissonDiskPattern(int dims, double relative_radius, double time_scale,
                                       Randomization r)
    : BasicPattern("poisson-disk", dims, {.needs_count = true, .can_fail = true}),
      randomization_(r),
      sets_(pool_size, [=](std::size_t n, std::uint64_t seed) {
        return poisson_disk_dart_throwing(dims, n, relative_radius, time_scale, seed,
                                          1000 + 1000 * n)
            .points;
      }) {}

std::size_t PoissonDiskPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  return place_precomputed(sets_.get(out.size()), key, dims_,
                           randomization_ == Randomization::ToroidalShift, out);
}

BestCandidatePattern::BestCandidatePattern(int dims, int quality, Randomization r)
    : BasicPattern("best-candidate", dims, {.progressive = true}),
      randomization_(r),
      sets_(pool_size, [=](std::size_t n, std::uint64_t seed) {
        return best_candidate_sequence(dims, n, quality, seed);
      }) {}

std::size_t BestCandidatePattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  return place_precomputed(sets_.get(out.size()), key, dims_,
                           randomization_ == Randomization::ToroidalShift, out);
}

}  // namespace shutter
