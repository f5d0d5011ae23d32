#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sampling/pattern.h"

namespace shutter {

struct PatternSpec {
  std::string name = "jittered";
  int dims = 3;
  bool padded = false;              // 3D as a 2D pattern plus shuffled stratified time
  bool randomized = true;           // per-pixel decorrelation; off shows a construction's raw set
  double jitter_extent = 0.5;       // semi-jittered: jitter as a fraction of the stratum
  double poisson_radius = 0.7;      // Poisson disk: d relative to the densest packing's 2·r_max
  double poisson_time_scale = 1.0;  // Poisson disk in 3D: weight of time in distances
  int best_candidate_quality = 10;  // Mitchell's q
};

// The CLI names of every pattern make_pattern() knows, in the order help text lists them.
const std::vector<std::string>& pattern_names();

// Throws InputError naming the valid choices when the name or a parameter is wrong.
std::unique_ptr<Pattern> make_pattern(const PatternSpec& spec);

}  // namespace shutter
