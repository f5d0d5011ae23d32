#include "sampling/designed_patterns.h"

#include <cmath>

#include "sampling/point_set_designs.h"

namespace shutter {

namespace {
constexpr std::size_t pool_size = 8;
}

PoissonDiskPattern::PoissonDiskPattern(int dims, double relative_radius, double time_scale,
                                       Randomization r)
    : BasicPattern("poisson-disk", dims,
                   {.needs_count = true, .can_fail = true, .max_points = poisson_disk_max_points}),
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

std::size_t best_candidate_max_points(int quality) {
  return static_cast<std::size_t>(std::sqrt(best_candidate_max_work / quality));
}

BestCandidatePattern::BestCandidatePattern(int dims, int quality, Randomization r)
    : BasicPattern("best-candidate", dims,
                   {.progressive = true, .max_points = best_candidate_max_points(quality)}),
      randomization_(r),
      sets_(pool_size, [=](std::size_t n, std::uint64_t seed) {
        return best_candidate_sequence(dims, n, quality, seed);
      }) {}

std::size_t BestCandidatePattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  return place_precomputed(sets_.get(out.size()), key, dims_,
                           randomization_ == Randomization::ToroidalShift, out);
}

}  // namespace shutter
