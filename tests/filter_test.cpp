#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "filter/pixel_filter.h"
#include "filter/shutter.h"
#include "test_support.h"

namespace shutter {
namespace {

double integrate(const auto& f, double a, double b, int n = 200000) {
  double sum = 0;
  const double h = (b - a) / n;
  for (int i = 0; i < n; ++i) sum += f(a + (i + 0.5) * h);
  return sum * h;
}

TEST(PixelFilter, EachIntegratesToOneAndVanishesBeyondItsRadius) {
  for (const auto& name : filters().names()) {
    for (double radius : {0.5, 1.0, 2.0, 3.0}) {
      const auto filter = make_filter(name, radius);
      SCOPED_TRACE(name + " radius " + std::to_string(radius));
      EXPECT_NEAR(integrate([&](double x) { return filter->profile(x); }, -radius, radius), 1.0,
                  1e-4);
      // The 2D filter is the product of two profiles, so it integrates to 1 too.
      EXPECT_NEAR(integrate([&](double y) {
                    return integrate([&](double x) { return filter->weight(x, y); }, -radius,
                                     radius, 400);
                  }, -radius, radius, 400),
                  1.0, 1e-4);
      for (double beyond : {radius, radius * 1.01, radius + 1}) {
        EXPECT_EQ(filter->profile(beyond), 0.0);
        EXPECT_EQ(filter->profile(-beyond - 1e-9), 0.0);
        EXPECT_EQ(filter->weight(beyond, 0), 0.0);
      }
    }
  }
}

TEST(PixelFilter, MitchellHasNegativeLobesAndDefaultsAreStandard) {
  const auto m = make_filter("mitchell");
  EXPECT_DOUBLE_EQ(m->radius(), 2.0);
  EXPECT_LT(m->profile(1.5), 0.0);
  EXPECT_GT(m->profile(0), 0.0);
  EXPECT_DOUBLE_EQ(make_filter("box")->radius(), 0.5);
  EXPECT_THROW(make_filter("lanczos"), InputError);
  EXPECT_THROW(make_filter("box", 100), InputError);
}

// A radius of 1e-200 made all-NaN frames and -3 silently became the default: both are refused,
// and the smallest radius allowed still gives finite weights that integrate to one.
TEST(PixelFilter, RadiiOutsideTheirRangeAreRefused) {
  for (const auto& name : filters().names()) {
    SCOPED_TRACE(name);
    for (double bad : {1e-200, 0.0, -3.0, 9.0, std::nan("")}) {
      EXPECT_THROW(make_filter(name, bad), InputError) << bad;
    }
    const auto smallest = make_filter(name, min_filter_radius);
    EXPECT_TRUE(std::isfinite(smallest->weight(0, 0)));
    EXPECT_NEAR(integrate([&](double x) { return smallest->profile(x); }, -min_filter_radius,
                          min_filter_radius),
                1.0, 1e-4);
  }
  const auto r = testing::run_shutter("render " + testing::source_path("scenes/wagon_wheel.toml") +
                                      " --frames 0 --filter tent --filter-radius=-3 -o x.mkv");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--filter-radius"), std::string::npos) << r.output;
}

TEST(Shutter, EveryShapeIntegratesToOneAndItsWarpIsItsInverseCdf) {
  for (const ShutterShapeEntry& entry : shutter_shapes()) {
    const std::string& name = entry.name;
    const Shutter s(0, 1, entry.shape, 0.2);
    SCOPED_TRACE(name);
    EXPECT_NEAR(integrate([&](double x) { return s.density(x); }, 0, 1), 1.0, 1e-6);
    EXPECT_NEAR(s.warp(0), 0.0, 1e-9);
    EXPECT_NEAR(s.warp(1), 1.0, 1e-9);
    // warp(u) = x where the CDF reaches u: check at several u against the integrated density.
    for (double u : {0.01, 0.1, 0.3, 0.5, 0.77, 0.95, 0.999}) {
      const double x = s.warp(u);
      EXPECT_NEAR(integrate([&](double t) { return s.density(t); }, 0, x, 20000), u, 2e-6)
          << "u " << u;
    }
    // Monotonic.
    double previous = -1;
    for (int i = 0; i <= 1000; ++i) {
      const double x = s.warp(i / 1000.0);
      EXPECT_GE(x, previous);
      previous = x;
    }
  }
}

TEST(Shutter, AnglesAndIntervals) {
  const Shutter half = Shutter::from_angle(180);
  EXPECT_DOUBLE_EQ(half.open(), 0);
  EXPECT_DOUBLE_EQ(half.close(), 0.5);
  EXPECT_TRUE(Shutter::from_angle(0).instantaneous());
  // A tent over two frame intervals, centred on the frame's interval.
  const Shutter wide(-0.5, 1.5, ShutterShape::Tent);
  EXPECT_DOUBLE_EQ(wide.time_at(0.5, 1.0, 0.1), 1.0 + 0.5 * 0.1);
  EXPECT_DOUBLE_EQ(wide.time_at(0, 1.0, 0.1), 1.0 - 0.05);
  EXPECT_THROW(Shutter(0, 1, ShutterShape::Trapezoid, 0.7), InputError);
}

}  // namespace
}  // namespace shutter
