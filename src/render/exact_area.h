#pragma once

#include <span>

#include "core/point2.h"

namespace shutter {

struct Box2 {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double area() const { return (x1 - x0) * (y1 - y0); }
};

// The exact area of the disk of radius r about (cx, cy) inside the box: the integral of the
// chord length over x, split where the circle crosses the box's horizontal edges so that each
// piece has the closed form (x·√(r²−x²) + r²·asin(x/r)) / 2.
double disk_box_area(double cx, double cy, double r, const Box2& box);

// The exact area of a convex polygon (either winding) inside the box: Sutherland–Hodgman
// clipping against the four edges, then the shoelace formula.
double convex_polygon_box_area(std::span<const Point2> polygon, const Box2& box);

}  // namespace shutter
