// Measured shutter curves (issue 19): piecewise linear, applied by inverse-CDF mapping and by
// the exact integrator's density, the same as the built-in shapes.
#include <gtest/gtest.h>

#include <fstream>

#include "analysis/image_metrics.h"
#include "app/shutter_curve_file.h"
#include "core/error.h"
#include "filter/shutter.h"
#include "render/exact_renderer.h"
#include "test_support.h"

namespace shutter {
namespace {

ShutterCurve curve_of(std::vector<CurvePoint> points) {
  return ShutterCurve(std::move(points));
}

Image sobol_frame(const Scene& scene, const Shutter& shutter, int spp = 64) {
  return testing::sobol_frame(scene, shutter, 3, spp);
}

Image exact_frame(const Scene& scene, const Shutter& shutter) {
  const BoxFilter box;
  return ExactRenderer(scene, scene.camera.width, scene.camera.height, shutter, box).render(3);
}

// warp is the inverse of the density's integral, for a curve with a flat stretch, a zero
// stretch and both slopes.
TEST(ShutterCurve, WarpInvertsTheIntegralOfTheDensity) {
  const ShutterCurve curve =
      curve_of({{0, 0}, {0.2, 1}, {0.4, 1}, {0.5, 0}, {0.6, 0}, {0.8, 2}, {1, 0.5}});
  auto integral = [&](double x) {  // trapezoids of 1e-5
    double sum = 0;
    constexpr int steps = 100000;
    for (int i = 0; i < steps; ++i) {
      const double a = x * i / steps, b = x * (i + 1) / steps;
      sum += 0.5 * (curve.density(a) + curve.density(b)) * (b - a);
    }
    return sum;
  };
  EXPECT_NEAR(integral(1), 1, 1e-9);
  for (double u : {0.0, 0.05, 0.2, 0.33, 0.5, 0.71, 0.9, 0.999}) {
    const double x = curve.warp(u);
    EXPECT_NEAR(integral(x), u, 1e-8) << u;
    EXPECT_FALSE(x > 0.5 && x < 0.6) << "no sample where the shutter passes nothing: " << u;
  }
}

TEST(ShutterCurve, ABoxCurveIsTheBoxShapeBitForBit) {
  const Scene scene = testing::wheel_scene(3.5);
  const Shutter curve(0, 0.5, curve_of({{0, 2}, {0.3, 2}, {1, 2}}));
  EXPECT_TRUE(curve.uniform());
  EXPECT_TRUE(sobol_frame(scene, curve) == sobol_frame(scene, Shutter(0, 0.5)));
  EXPECT_TRUE(exact_frame(scene, curve) == exact_frame(scene, Shutter(0, 0.5)));
}

// The tent curve's inverse CDF is the tent shape's, so frames agree to rounding; the exact
// integrator weighs by the same density.
TEST(ShutterCurve, ATentCurveIsTheTentShape) {
  const Scene scene = testing::wheel_scene(3.5);
  const Shutter curve(-0.5, 1.5, curve_of({{0, 0}, {0.5, 1}, {1, 0}}));
  const Shutter tent(-0.5, 1.5, ShutterShape::Tent);
  for (int i = 0; i <= 1000; ++i) {
    EXPECT_NEAR(curve.warp(i / 1000.0 * 0.999999), tent.warp(i / 1000.0 * 0.999999), 1e-12);
  }
  EXPECT_LT(frame_error(sobol_frame(scene, curve), sobol_frame(scene, tent)).rmse, 1e-6);
  EXPECT_LT(frame_error(exact_frame(scene, curve), exact_frame(scene, tent)).rmse, 1e-5);
}

// The shipped leaf-shutter curve, exact against samples, and neither a box nor a tent.
TEST(ShutterCurve, TheExactIntegratorAgreesWithSamplesThroughAMeasuredCurve) {
  const Scene scene = testing::wheel_scene(2.5);
  const Shutter leaf(0, 1, read_shutter_curve(testing::source_path("scenes/leaf_shutter.csv")));
  const Image exact = exact_frame(scene, leaf);
  EXPECT_LT(frame_error(exact, sobol_frame(scene, leaf, 16384)).rmse, 1e-3);
  EXPECT_GT(frame_error(exact, exact_frame(scene, Shutter(0, 1))).rmse, 3e-3);
  EXPECT_GT(frame_error(exact, exact_frame(scene, Shutter(0, 1, ShutterShape::Tent))).rmse, 3e-3);
}

TEST(ShutterCurve, BadCurvesAreInputErrorsNamingTheLine) {
  testing::TempDir dir;
  const std::string wheel = testing::source_path("scenes/spinning_wheel.toml");
  auto csv = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const std::pair<std::string, std::string> bad[] = {
      {"tau,weight\n0,0\n0.5,-1\n1,0\n", "n.csv:3: a weight must not be negative"},
      {"0,0\n0.5,1\n1.5,0\n", "n.csv:3: tau must lie in [0, 1]"},
      {"0,0\n0.6,1\n0.4,1\n1,0\n", "n.csv:3: tau must increase"},
      {"0,0\n1,0\n", "every weight is 0"},
      {"0,0\n0.5;1\n1,0\n", "n.csv:2: expected tau,weight"},
      {"# only a comment\n", "at least two points"},
  };
  for (const auto& [text, says] : bad) {
    testing::expect_refused(
        "render " + wheel + " --shutter-curve " + csv("n.csv", text) + " -o " + dir / "x.png",
        says);
  }
  std::ofstream(dir / "s.toml") << "[animation]\nshutter_angle = 180\n"
                                   "shutter_curve = [[0, 0], [0.5, 1], [0.5, 1], [1, 0]]\n"
                                   "[[wheel]]\n";
  testing::expect_refused("render " + dir / "s.toml" + " -o " + dir / "x.png",
                          "s.toml:3:36: animation.shutter_curve[2]: tau must increase");
  testing::expect_refused("render " + wheel + " --shutter-curve " +
                              testing::source_path("scenes/leaf_shutter.csv") +
                              " --shutter-shape tent -o " + dir / "x.png",
                          "not both");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

// A curve in the scene is the shutter unless the command line names a shape or a curve.
TEST(ShutterCurve, TheScenesCurveGivesWayToTheCommandLine) {
  testing::TempDir dir;
  std::ofstream(dir / "s.toml") << "[camera]\nresolution = [32, 18]\n"
                                   "[animation]\nshutter_angle = 360\nframes = 1\n"
                                   "shutter_curve = [[0, 0], [0.5, 1], [1, 0]]\n"
                                   "[[wheel]]\nspeed = 2\n";
  const std::string render = "render " + dir / "s.toml" + " -q --spp 4 ";
  ASSERT_EQ(testing::run_shutter(render + "-o " + dir / "curve_%d.exr").status, 0);
  ASSERT_EQ(testing::run_shutter(render + "--shutter-shape tent -o " + dir / "tent_%d.exr").status,
            0);
  ASSERT_EQ(testing::run_shutter(render + "--shutter-shape box -o " + dir / "box_%d.exr").status,
            0);
  EXPECT_EQ(testing::read_file(dir / "curve_0.exr"), testing::read_file(dir / "tent_0.exr"));
  EXPECT_NE(testing::read_file(dir / "curve_0.exr"), testing::read_file(dir / "box_0.exr"));
}

}  // namespace
}  // namespace shutter
