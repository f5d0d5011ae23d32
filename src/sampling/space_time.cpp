#include "sampling/space_time.h"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace shutter {

const NamedTable<SpaceTimeEntry>& space_time_modes() {
  static const NamedTable<SpaceTimeEntry> table(
      "--space-time",
      {{"motion", "shaped per pixel to how far its content moves during the shutter",
        SpaceTime::Motion},
       {"cube", "joint space-time strata as near to cubes as n allows", SpaceTime::Cube},
       {"padded", "2D positions with times from a shuffled 1D stratification", SpaceTime::Padded}});
  return table;
}

const std::string& space_time_name(SpaceTime mode) {
  for (const std::string& name : space_time_modes().names()) {
    if (space_time_modes().at(name).mode == mode) return space_time_modes().at(name).name;
  }
  return space_time_modes().at("cube").name;
}

namespace {

// One way of writing n as nx · ny · nt, with the reciprocals the cost weighs.
struct Factorisation {
  Strata strata;
  double per_x, per_y, per_t;
};

// Every way of writing n as nx · ny · nt, those the ties go to first: nx == ny, then more
// spatial strata. Patterns ask for the same n pixel after pixel: the last list is kept per
// thread.
const std::vector<Factorisation>& factorisations(std::size_t n) {
  thread_local std::size_t last_n = 0;
  thread_local std::vector<Factorisation> last;
  if (n != last_n) {
    last.clear();
    for (std::size_t a = 1; a <= n; ++a) {
      if (n % a != 0) continue;
      for (std::size_t b = 1; b <= n / a; ++b) {
        if ((n / a) % b != 0) continue;
        const Strata s{a, b, n / a / b};
        last.push_back({s, 1.0 / s.nx, 1.0 / s.ny, 1.0 / s.nt});
      }
    }
    std::ranges::stable_sort(last, {}, [](const Factorisation& f) {
      return std::pair(f.strata.nx == f.strata.ny ? 0 : 1,
                       -static_cast<double>(f.strata.nx * f.strata.ny));
    });
    last_n = n;
  }
  return last;
}

}  // namespace

Strata motion_strata(std::size_t n, const PixelMotion& motion) {
  if (n <= 1) return {};
  Strata best{1, 1, n};
  double lowest = std::numeric_limits<double>::infinity();
  for (const Factorisation& f : factorisations(n)) {
    const double cost =
        motion.heading_x * f.per_x + motion.heading_y * f.per_y + motion.fastest * f.per_t;
    if (cost < lowest) {
      lowest = cost;
      best = f.strata;
    }
  }
  return best;
}

}  // namespace shutter
