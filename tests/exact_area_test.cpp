#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "render/exact_area.h"

namespace shutter {
namespace {

TEST(ExactArea, AxisAlignedSpokeCoveringHalfAPixel) {
  const Box2 pixel{0, 0, 1, 1};
  const std::vector<Point2> spoke{{-3, 0.5}, {3, 0.5}, {3, 2}, {-3, 2}};
  EXPECT_DOUBLE_EQ(convex_polygon_box_area(spoke, pixel), 0.5);
  // Winding does not matter; a polygon beside the pixel covers nothing.
  const std::vector<Point2> reversed{{-3, 2}, {3, 2}, {3, 0.5}, {-3, 0.5}};
  EXPECT_DOUBLE_EQ(convex_polygon_box_area(reversed, pixel), 0.5);
  const std::vector<Point2> beside{{1, 0}, {2, 0}, {2, 1}, {1, 1}};
  EXPECT_DOUBLE_EQ(convex_polygon_box_area(beside, pixel), 0.0);
}

TEST(ExactArea, DiagonalSquareHasKnownOverlap) {
  // A unit square turned 45° about the pixel's corner (0, 0) covers a right triangle of it.
  const double h = std::sqrt(0.5);
  const std::vector<Point2> diamond{{0, -h}, {h, 0}, {0, h}, {-h, 0}};
  EXPECT_NEAR(convex_polygon_box_area(diamond, {0, 0, 1, 1}), 0.25, 1e-15);
}

TEST(ExactArea, DiskFullyInsideAPixelIsPiRSquared) {
  EXPECT_NEAR(disk_box_area(0.5, 0.5, 0.3, {0, 0, 1, 1}), std::numbers::pi * 0.09, 1e-15);
  EXPECT_NEAR(disk_box_area(0, 0, 2, {-5, -5, 5, 5}), std::numbers::pi * 4, 1e-13);
  EXPECT_EQ(disk_box_area(0, 0, 1, {2, 2, 3, 3}), 0.0);
  // A half disk, a quarter disk.
  EXPECT_NEAR(disk_box_area(0, 0, 1, {0, -2, 2, 2}), std::numbers::pi / 2, 1e-14);
  EXPECT_NEAR(disk_box_area(0, 0, 1, {0, 0, 2, 2}), std::numbers::pi / 4, 1e-14);
}

// Brute force: the midpoint rule on chord lengths along x with a million columns, whose own
// error is far below the 1e-6 asked.
double numeric_disk_box_area(double cx, double cy, double r, const Box2& b) {
  const int n = 1'000'000;
  double sum = 0;
  const double h = (b.x1 - b.x0) / n;
  for (int i = 0; i < n; ++i) {
    const double x = b.x0 + (i + 0.5) * h - cx;
    if (std::abs(x) >= r) continue;
    const double half = std::sqrt(r * r - x * x);
    sum += std::max(0.0, std::min(b.y1, cy + half) - std::max(b.y0, cy - half));
  }
  return sum * h;
}

TEST(ExactArea, PixelsStraddlingACircleMatchNumericIntegration) {
  const double cx = 10.3, cy = -4.7, r = 6.25;
  int tested = 0;
  for (int y = -12; y <= 2; ++y) {
    for (int x = 3; x <= 17; ++x) {
      const Box2 pixel{double(x), double(y), x + 1.0, y + 1.0};
      const double a = disk_box_area(cx, cy, r, pixel);
      if (a <= 0 || a >= 1) continue;  // only pixels the edge crosses
      EXPECT_NEAR(a, numeric_disk_box_area(cx, cy, r, pixel), 1e-6) << x << "," << y;
      ++tested;
    }
  }
  EXPECT_GT(tested, 30);
  // Boxes larger than the disk, cut through the centre and touching a cap only.
  for (const Box2& b : {Box2{4, -6, 20, -4.2}, Box2{15.5, -8, 17, -1}, Box2{9, -11.5, 11, -10.7}}) {
    EXPECT_NEAR(disk_box_area(cx, cy, r, b), numeric_disk_box_area(cx, cy, r, b), 1e-6);
  }
}

}  // namespace
}  // namespace shutter
