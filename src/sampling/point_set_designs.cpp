#include "sampling/point_set_designs.h"

#include <cmath>
#include <numbers>

#include "core/split_mix64.h"
#include "sampling/toroidal_grid.h"

namespace shutter {

namespace {

SamplePoint uniform_point(SplitMix64& rng, int dims) {
  SamplePoint p{rng.next_double(), rng.next_double(), 0};
  if (dims == 3) p.t = rng.next_double();
  return p;
}

}  // namespace

double max_packing_radius(int dims, std::size_t n, double time_scale) {
  const double count = static_cast<double>(n);
  if (dims == 2) return std::sqrt(1.0 / (2.0 * std::sqrt(3.0) * count));
  return std::cbrt(time_scale / (4.0 * std::numbers::sqrt2 * count));
}

DartThrowingResult poisson_disk_dart_throwing(int dims, std::size_t n, double relative_radius,
                                              double time_scale, std::uint64_t seed,
                                              std::size_t max_attempts) {
  const double d = relative_radius * 2.0 * max_packing_radius(dims, n, time_scale);
  ToroidalGrid grid(dims, n, time_scale);
  SplitMix64 rng(seed, 0xd1ce);
  DartThrowingResult result;
  while (grid.size() < n && result.attempts < max_attempts) {
    ++result.attempts;
    const SamplePoint candidate = uniform_point(rng, dims);
    if (grid.nearest_squared(candidate, d * d) >= d * d) grid.insert(candidate);
  }
  result.points = grid.points();
  return result;
}

std::vector<SamplePoint> best_candidate_sequence(int dims, std::size_t n, int quality,
                                                 std::uint64_t seed) {
  ToroidalGrid grid(dims, n);
  SplitMix64 rng(seed, 0xbe57);
  if (n > 0) grid.insert(uniform_point(rng, dims));
  while (grid.size() < n) {
    const std::size_t candidates = grid.size() * static_cast<std::size_t>(quality);
    SamplePoint best{};
    double best_distance = -1;
    for (std::size_t c = 0; c < candidates; ++c) {
      const SamplePoint candidate = uniform_point(rng, dims);
      // A candidate nearer to some point than the best so far cannot win: stop looking.
      const double d = grid.nearest_squared(candidate, best_distance);
      if (d > best_distance) {
        best_distance = d;
        best = candidate;
      }
    }
    grid.insert(best);
  }
  return grid.points();
}

}  // namespace shutter
