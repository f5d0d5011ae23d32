#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "render/exact_area.h"

namespace shutter {

// A box on the film grown by a radius: a picket's swept bounds (radius 0), a wheel's disk (a
// point, or the segment its centre moves along, grown by the wheel's radius). Film pixels.
struct FilmRegion {
  Box2 box;
  double radius = 0;
};

// Whether the two regions share a point: the distance between their boxes is at most the sum
// of their radii.
bool regions_meet(const FilmRegion& a, const FilmRegion& b);

// Everything one object can cover during an exposure, as regions whose union holds it.
using FilmFootprint = std::vector<FilmRegion>;

// The first two objects (by index) whose footprints meet inside `film`, or nullopt. A sweep
// over the regions sorted by their left edge, so that a fence's thousands of pickets are not
// tested against every other object's.
std::optional<std::pair<std::size_t, std::size_t>> first_overlap(
    const std::vector<FilmFootprint>& footprints, const Box2& film);

}  // namespace shutter
