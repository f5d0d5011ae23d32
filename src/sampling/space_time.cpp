#include "sampling/space_time.h"

#include <tuple>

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

Strata motion_strata(std::size_t n, const PixelMotion& motion) {
  if (n <= 1) return {};
  auto cost = [&](const Strata& s) {
    return std::make_tuple(
        motion.heading_x / s.nx + motion.heading_y / s.ny + motion.fastest / s.nt,
        s.nx == s.ny ? 0 : 1, -static_cast<double>(s.nx * s.ny));
  };
  Strata best{1, 1, n};
  for (std::size_t a = 1; a <= n; ++a) {
    if (n % a != 0) continue;
    for (std::size_t b = 1; b <= n / a; ++b) {
      if ((n / a) % b != 0) continue;
      const Strata s{a, b, n / a / b};
      if (cost(s) < cost(best)) best = s;
    }
  }
  return best;
}

}  // namespace shutter
