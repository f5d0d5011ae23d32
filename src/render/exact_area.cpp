#include "render/exact_area.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace shutter {

namespace {

// ∫ √(r² − x²) dx.
double half_chord_integral(double x, double r) {
  const double c = std::clamp(x / r, -1.0, 1.0);
  return 0.5 * (x * r * std::sqrt(std::max(0.0, 1 - c * c)) + r * r * std::asin(c));
}

// Whether the convex polygon (either winding) holds all four corners of the box, and so all
// of it: the usual case of a pixel inside a wide spoke, which then needs no clipping.
bool contains_box(std::span<const Point2> polygon, const Box2& box) {
  const Point2 corners[4] = {
      {box.x0, box.y0}, {box.x1, box.y0}, {box.x1, box.y1}, {box.x0, box.y1}};
  bool left = true, right = true;  // every corner on that side of every edge
  for (std::size_t i = 0; i < polygon.size() && (left || right); ++i) {
    const Point2& p = polygon[i];
    const Point2& q = polygon[i + 1 == polygon.size() ? 0 : i + 1];
    for (const Point2& c : corners) {
      const double cross = (q.x - p.x) * (c.y - p.y) - (q.y - p.y) * (c.x - p.x);
      left = left && cross >= 0;
      right = right && cross <= 0;
    }
  }
  // Both only if every product is 0: a polygon of no area, which holds nothing.
  return left != right;
}

}  // namespace

double disk_box_area(double cx, double cy, double r, const Box2& box) {
  const double x0 = std::max(box.x0 - cx, -r), x1 = std::min(box.x1 - cx, r);
  const double y0 = box.y0 - cy, y1 = box.y1 - cy;
  if (x0 >= x1 || y0 >= y1 || y0 >= r || y1 <= -r) return 0;
  // Inside each piece, the chord's top is either the circle or y1 and its bottom either the
  // circle or y0; they change only where the circle's height equals |y0| or |y1|.
  // Unused slots hold +inf and sort to the end: sorting the whole array, of a size known at
  // compile time, also keeps GCC 12 from a false -Warray-bounds in std::sort.
  constexpr double unused = std::numeric_limits<double>::infinity();
  std::array<double, 6> cuts{x0, x1, unused, unused, unused, unused};
  std::size_t count = 2;
  for (double y : {y0, y1}) {
    if (std::abs(y) < r) {
      const double x = std::sqrt(r * r - y * y);
      for (double c : {-x, x}) {
        if (c > x0 && c < x1) cuts[count++] = c;
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  double area = 0;
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (b <= a) continue;
    const double m = 0.5 * (a + b), h = std::sqrt(std::max(0.0, r * r - m * m));
    const bool top_is_circle = h < y1;
    const bool bottom_is_circle = -h > y0;
    const double top = top_is_circle ? h : y1, bottom = bottom_is_circle ? -h : y0;
    if (top <= bottom) continue;
    const double upper =
        top_is_circle ? half_chord_integral(b, r) - half_chord_integral(a, r) : y1 * (b - a);
    const double lower =
        bottom_is_circle ? -(half_chord_integral(b, r) - half_chord_integral(a, r)) : y0 * (b - a);
    area += upper - lower;
  }
  return area;
}

double convex_polygon_box_area(std::span<const Point2> polygon, const Box2& box) {
  // At most 4 + n vertices after clipping a convex n-gon by four half-planes.
  constexpr std::size_t capacity = 32;
  if (polygon.size() < 3 || polygon.size() > capacity - 4) return 0;
  Box2 bounds{polygon[0].x, polygon[0].y, polygon[0].x, polygon[0].y};
  for (const Point2& p : polygon) {
    bounds = {std::min(bounds.x0, p.x), std::min(bounds.y0, p.y), std::max(bounds.x1, p.x),
              std::max(bounds.y1, p.y)};
  }
  if (bounds.x0 >= box.x1 || bounds.x1 <= box.x0 || bounds.y0 >= box.y1 || bounds.y1 <= box.y0) {
    return 0;
  }
  if (contains_box(polygon, box)) return box.area();
  std::array<Point2, capacity> first, second;
  std::copy(polygon.begin(), polygon.end(), first.begin());
  Point2* in = first.data();
  Point2* out = second.data();
  std::size_t n = polygon.size();
  // Each edge of the box that cuts the polygon's bounds: keep points with
  // sign * (coordinate - bound) >= 0, into the other buffer. Edges that miss the bounds keep
  // every point and are skipped.
  auto clip = [&](bool along_x, double bound, double sign) {
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Point2& p = in[i];
      const Point2& q = in[i + 1 == n ? 0 : i + 1];
      const double dp = sign * ((along_x ? p.x : p.y) - bound);
      const double dq = sign * ((along_x ? q.x : q.y) - bound);
      if (dp >= 0) out[m++] = p;
      if ((dp >= 0) != (dq >= 0)) {
        const double s = dp / (dp - dq);
        out[m++] = {p.x + s * (q.x - p.x), p.y + s * (q.y - p.y)};
      }
    }
    std::swap(in, out);
    n = m;
  };
  if (bounds.x0 < box.x0) clip(true, box.x0, 1);
  if (n && bounds.x1 > box.x1) clip(true, box.x1, -1);
  if (n && bounds.y0 < box.y0) clip(false, box.y0, 1);
  if (n && bounds.y1 > box.y1) clip(false, box.y1, -1);
  // From the box's corner: the clipped polygon lies in the box, so the products stay as small
  // as the box, and the thin strips of a rolling-shutter pixel keep their digits.
  double twice = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 p{in[i].x - box.x0, in[i].y - box.y0};
    const Point2& next = in[i + 1 == n ? 0 : i + 1];
    const Point2 q{next.x - box.x0, next.y - box.y0};
    twice += p.x * q.y - q.x * p.y;
  }
  return 0.5 * std::abs(twice);
}

}  // namespace shutter
