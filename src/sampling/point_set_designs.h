#pragma once

#include <cstdint>
#include <vector>

#include "sampling/sample_point.h"

namespace shutter {

// The radius of n equal disks (spheres in 3D) packed as densely as possible on the unit torus:
// hexagonal in 2D (r = sqrt(1 / (2√3 n))), face-centred cubic in 3D (r³ = s / (4√2 n) for a
// time axis scaled by s). Minimum distances are quoted relative to 2·r_max.
double max_packing_radius(int dims, std::size_t n, double time_scale = 1.0);

struct DartThrowingResult {
  std::vector<SamplePoint> points;  // fewer than asked when the attempts ran out
  std::size_t attempts = 0;
};

// Poisson-disk points by dart throwing: uniform candidates, each kept if no kept point lies
// within distance d = relative_radius · 2 r_max(n) (toroidal; time scaled by time_scale in 3D).
// Stops after max_attempts candidates, so it never loops: the result says how many it placed.
DartThrowingResult poisson_disk_dart_throwing(int dims, std::size_t n, double relative_radius,
                                              double time_scale, std::uint64_t seed,
                                              std::size_t max_attempts);

// Mitchell's best-candidate sequence: the first point is uniform; the (k+1)-th is the farthest
// from the k points before it among k·quality uniform candidates. Progressive: each prefix is a
// good set, and a longer run with the same seed extends a shorter one.
std::vector<SamplePoint> best_candidate_sequence(int dims, std::size_t n, int quality,
                                                 std::uint64_t seed);

}  // namespace shutter
