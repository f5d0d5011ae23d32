#pragma once

#include <cstddef>
#include <string>

#include "core/named_table.h"
#include "sampling/pixel_motion.h"
#include "sampling/strata.h"

namespace shutter {

// How a 3D pattern spreads its points over space and shutter time (docs/sampling.md, Space and
// time together):
enum class SpaceTime {
  Cube,    // jointly, in strata as near to cubes as the count allows: K x K x K
  Padded,  // the 2D pattern's positions, each given a time from a shuffled 1D stratification
  Motion,  // shaped per pixel to how far its content moves during the shutter
};

struct SpaceTimeEntry {
  std::string name;
  std::string help;
  SpaceTime mode;
};

const NamedTable<SpaceTimeEntry>& space_time_modes();  // --space-time
const std::string& space_time_name(SpaceTime mode);

// The strata of n points for a pixel moving as `motion` says (sample-domain widths per
// shutter). A jittered estimate's variance grows with the number of strata a moving edge
// cuts, and in an nx × ny × nt grid the plane an edge sweeps through (x, y, t) cuts about
// n·(|cos φ|/nx + |sin φ|/ny + speed/nt) of them, for an edge whose normal, along its motion,
// is at angle φ: so the grid of the factorisations of n that minimises that.
// Still content gets spatial strata alone, slow content near-cubes, content crossing many
// domains one stratum per time slab.
// Ties go to nx == ny, then to more spatial strata.
Strata motion_strata(std::size_t n, const PixelMotion& motion);

}  // namespace shutter
