#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/named_table.h"
#include "sampling/pattern.h"
#include "sampling/space_time.h"

namespace shutter {

struct PatternSpec {
  std::string name = "jittered";
  int dims = 3;
  // How a 3D pattern spreads points over space and time. The library makes the pattern as
  // designed (cube); the commands default to motion.
  SpaceTime space_time = SpaceTime::Cube;
  bool randomized = true;           // per-pixel decorrelation; off shows a construction's raw set
  double jitter_extent = 0.5;       // semi-jittered: jitter as a fraction of the stratum
  double poisson_radius = 0.7;      // Poisson disk: d relative to the densest packing's 2·r_max
  double poisson_time_scale = 1.0;  // Poisson disk in 3D: weight of time in distances
  int best_candidate_quality = 10;  // Mitchell's q
};

// A pattern of the table: its name, help line, and how to make it in 2 or 3 dimensions from a
// spec (which it checks for the parameters it reads); and, for a pattern that shapes itself
// to motion other than by choosing between its joint and padded points, how to make that.
struct PatternEntry {
  std::string name;
  std::string help;
  std::function<std::unique_ptr<Pattern>(const PatternSpec&, int dims)> make;
  std::function<std::unique_ptr<Pattern>(const PatternSpec&)> make_motion_shaped = nullptr;
};

// Every pattern make_pattern() knows, in the order help text lists them: --pattern.
const NamedTable<PatternEntry>& patterns();

// Throws InputError naming the valid choices when the name or a parameter is wrong.
std::unique_ptr<Pattern> make_pattern(const PatternSpec& spec);

// Throws InputError, naming `option` (--spp, --n), when a pixel would ask the pattern for more
// points than it designs in reasonable time (PatternTraits::max_points).
void check_point_count(const Pattern& pattern, std::size_t n, const std::string& option);

}  // namespace shutter
