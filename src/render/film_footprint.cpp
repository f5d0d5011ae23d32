#include "render/film_footprint.h"

#include <algorithm>
#include <cmath>

namespace shutter {

namespace {

// The region's box grown by its radius: what the sweep orders and prunes by.
Box2 bounds(const FilmRegion& r) {
  return {r.box.x0 - r.radius, r.box.y0 - r.radius, r.box.x1 + r.radius, r.box.y1 + r.radius};
}

bool boxes_meet(const Box2& a, const Box2& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

struct Tagged {
  Box2 bounds;
  const FilmRegion* region;
  std::size_t object;
};

}  // namespace

bool regions_meet(const FilmRegion& a, const FilmRegion& b) {
  const double gap_x = std::max({0.0, a.box.x0 - b.box.x1, b.box.x0 - a.box.x1});
  const double gap_y = std::max({0.0, a.box.y0 - b.box.y1, b.box.y0 - a.box.y1});
  return std::hypot(gap_x, gap_y) <= a.radius + b.radius;
}

std::optional<std::pair<std::size_t, std::size_t>> first_overlap(
    const std::vector<FilmFootprint>& footprints, const Box2& film) {
  std::vector<Tagged> regions;
  for (std::size_t object = 0; object < footprints.size(); ++object) {
    for (const FilmRegion& r : footprints[object]) {
      if (boxes_meet(bounds(r), film)) regions.push_back({bounds(r), &r, object});
    }
  }
  std::sort(regions.begin(), regions.end(),
            [](const Tagged& a, const Tagged& b) { return a.bounds.x0 < b.bounds.x0; });
  std::optional<std::pair<std::size_t, std::size_t>> first;
  std::vector<const Tagged*> active;  // regions whose right edge the sweep has not passed
  for (const Tagged& r : regions) {
    std::erase_if(active, [&](const Tagged* a) { return a->bounds.x1 < r.bounds.x0; });
    for (const Tagged* a : active) {
      if (a->object == r.object || !boxes_meet(a->bounds, r.bounds)) continue;
      if (!regions_meet(*a->region, *r.region)) continue;
      const std::pair pair{std::min(a->object, r.object), std::max(a->object, r.object)};
      if (!first || pair < *first) first = pair;
    }
    active.push_back(&r);
  }
  return first;
}

}  // namespace shutter
