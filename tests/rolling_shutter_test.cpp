// Rolling shutters (issue 19): each line of the film opens its shutter after the one before,
// in every integrator. Closed-form predictions of the skew, the exact reference against many
// samples, and the cases that must not change.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <vector>

#include "analysis/image_metrics.h"
#include "app/shutter_curve_file.h"
#include "objects/fence.h"
#include "objects/scene_loader.h"
#include "render/integrator_registry.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

struct Render {
  std::string integrator = "pattern";
  std::string pattern = "sobol";
  int spp = 16;
  Shutter shutter = Shutter::from_angle(180);
  std::string refiner = "corners";
};

Image render_frame(const Scene& scene, std::int64_t frame, const Render& r) {
  EmbreeDevice device;
  const SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = r.pattern, .dims = 3});
  const BoxFilter box;
  AdaptiveSettings adaptive;
  adaptive.refiner = r.refiner;
  RenderSettings settings;
  settings.width = scene.camera.width;
  settings.height = scene.camera.height;
  settings.samples_per_pixel = r.spp;
  settings.seed = 3;
  settings.shutter = r.shutter;
  const IntegratorSetup setup{.geometry = geometry,
                              .pattern = *pattern,
                              .filter = box,
                              .settings = settings,
                              .adaptive = adaptive};
  return make_integrator(r.integrator, setup)->render(frame);
}

Scene rolled(Scene scene, const std::string& order, double skew) {
  scene.camera.readout = {.order = order, .skew = skew};
  return scene;
}

const std::vector<Render>& every_integrator() {
  static const std::vector<Render> all{
      {.integrator = "pattern"},
      {.integrator = "adaptive", .refiner = "corners"},
      {.integrator = "adaptive", .refiner = "progressive"},
      {.integrator = "exact"},
  };
  return all;
}

TEST(RollingShutter, AZeroSkewIsBitIdenticalToTheGlobalShutterInEveryIntegrator) {
  const Scene scene = testing::wheel_scene(3.5);
  for (const Render& r : every_integrator()) {
    const Image global = render_frame(scene, 2, r);
    for (const auto& order : {"top-to-bottom", "right-to-left"}) {
      EXPECT_TRUE(render_frame(rolled(scene, order, 0), 2, r) == global)
          << r.integrator << " " << r.refiner << " " << order;
    }
  }
}

TEST(RollingShutter, AStillSceneIsUnchangedByAnyReadout) {
  const Scene scene = testing::wheel_scene(0);
  for (const Render& r : every_integrator()) {
    const Image global = render_frame(scene, 2, r);
    for (const ReadoutOrder& order : readout_orders()) {
      const Image rolling = render_frame(rolled(scene, order.name, 1), 2, r);
      EXPECT_LT(frame_error(rolling, global).rmse, 1e-6) << r.integrator << " " << order.name;
    }
  }
}

// One picket, 0.4 units wide, side-on to an orthographic camera of 40 pixels a unit, moving
// along x at `speed` units a second at 24 fps.
Scene moving_picket(double speed) {
  Scene scene;
  scene.source = "test-picket";
  scene.camera.width = 96;
  scene.camera.height = 64;
  scene.camera.projection = OrthographicProjection{.height = 1.6};
  scene.animation = {.fps = 24, .frames = 4};
  scene.background = {0, 0, 0};
  Fence fence;
  fence.pickets = 1;
  fence.picket_width = 0.4;
  fence.height = 2;
  fence.origin = {-0.2 - speed / 24, -1, 0};  // centred at frame 1
  fence.velocity = speed;
  fence.color = {1, 1, 1};
  scene.add(fence);
  return scene;
}

// Per row, where the picket's coverage is centred along x (pixels), and its width.
struct RowCoverage {
  double centre, width;
};
RowCoverage row_coverage(const Image& image, int y) {
  double sum = 0, moment = 0;
  for (int x = 0; x < image.width(); ++x) {
    sum += image.at(x, y).r;
    moment += (x + 0.5) * image.at(x, y).r;
  }
  return {moment / sum, sum};
}

// Least-squares slope of the rows' centres against y.
double lean(const Image& image) {
  std::vector<double> ys, xs;
  for (int y = 0; y < image.height(); ++y) {
    ys.push_back(y + 0.5);
    xs.push_back(row_coverage(image, y).centre);
  }
  const double n = static_cast<double>(ys.size());
  const double my = std::accumulate(ys.begin(), ys.end(), 0.0) / n;
  const double mx = std::accumulate(xs.begin(), xs.end(), 0.0) / n;
  double syy = 0, sxy = 0;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    syy += (ys[i] - my) * (ys[i] - my);
    sxy += (ys[i] - my) * (xs[i] - mx);
  }
  return sxy / syy;
}

// Row y opens skew·y/H of a frame late, when the picket has moved on by speed·that: its
// edges lean by speed (pixels a second) · skew · frame duration / H pixels a row.
TEST(RollingShutter, AMovingPicketLeansByThePredictedSkew) {
  const double speed = 0.6, skew = 0.75, pixels_per_unit = 40;
  const Scene scene = rolled(moving_picket(speed), "top-to-bottom", skew);
  const double predicted = speed * pixels_per_unit * skew / 24 / scene.camera.height;
  for (const Render& r : {Render{.spp = 64, .shutter = Shutter::from_angle(0)},
                          Render{.integrator = "exact", .shutter = Shutter::from_angle(0)},
                          Render{.integrator = "exact", .shutter = Shutter::from_angle(180)}}) {
    const Image image = render_frame(scene, 1, r);
    EXPECT_NEAR(lean(image), predicted, 0.01 * predicted) << r.integrator;
    EXPECT_NEAR(lean(render_frame(rolled(scene, "bottom-to-top", skew), 1, r)), -predicted,
                0.01 * predicted)
        << r.integrator;
  }
  EXPECT_NEAR(lean(render_frame(moving_picket(speed), 1, {})), 0, 1e-3);
}

// Read column by column in the direction it moves, the picket is caught later the further
// right it is: column x sees its left edge at x0 + v·skew·T·x/W, so it spans w / (1 − k) with
// k = v·skew·T/W, v in pixels a second. Against the motion, w / (1 + k).
TEST(RollingShutter, AColumnReadoutStretchesAPicketMovingWithIt) {
  const double speed = 1.2, skew = 0.5, pixels_per_unit = 40;
  const Scene scene = moving_picket(speed);
  const double k = speed * pixels_per_unit * skew / 24 / scene.camera.width;
  const double width = 0.4 * pixels_per_unit;
  const Render instant{.integrator = "exact", .shutter = Shutter::from_angle(0)};
  const int row = scene.camera.height / 2;
  EXPECT_NEAR(
      row_coverage(render_frame(rolled(scene, "left-to-right", skew), 1, instant), row).width,
      width / (1 - k), 1e-3);
  EXPECT_NEAR(
      row_coverage(render_frame(rolled(scene, "right-to-left", skew), 1, instant), row).width,
      width / (1 + k), 1e-3);
}

// The exact reference under a rolling shutter integrates each pixel's box over y (or x) too:
// against 16,384 Sobol' samples a pixel (65,536 in docs/rolling-shutter.md), on the wheel and
// the fence, box, tent and the shipped leaf-shutter curve, and it differs from the global
// shutter's by far more, so that a readout both ignored cannot pass.
TEST(RollingShutter, TheExactReferenceAgreesWithManySamples) {
  Scene fence = load_scene(testing::source_path("scenes/picket_fence.toml"));
  fence.camera.width = 48;
  fence.camera.height = 27;
  struct Case {
    Scene scene;
    std::int64_t frame;
    std::string order;
    Shutter shutter;
  };
  const std::vector<Case> cases{
      {testing::wheel_scene(5.5, 48, 27), 3, "top-to-bottom", Shutter::from_angle(0)},
      {testing::wheel_scene(2.5, 48, 27), 3, "left-to-right", Shutter(0, 0.5, ShutterShape::Tent)},
      {fence, 5, "bottom-to-top", Shutter::from_angle(90)},
      {fence, 5, "right-to-left", Shutter(0, 0.5, ShutterShape::Tent)},
      {testing::wheel_scene(2.5, 48, 27), 3, "bottom-to-top",
       Shutter(0, 0.5, read_shutter_curve(testing::source_path("scenes/leaf_shutter.csv")))},
  };
  for (const Case& c : cases) {
    const Scene scene = rolled(c.scene, c.order, 1);
    const Image exact = render_frame(scene, c.frame, {.integrator = "exact", .shutter = c.shutter});
    const Image sobol = render_frame(scene, c.frame, {.spp = 16384, .shutter = c.shutter});
    const Image global =
        render_frame(c.scene, c.frame, {.integrator = "exact", .shutter = c.shutter});
    EXPECT_LT(frame_error(exact, sobol).rmse, 1e-3) << c.scene.source << " " << c.order;
    EXPECT_GT(frame_error(exact, global).rmse, 3e-3) << c.scene.source << " " << c.order;
  }
}

// Both refiners trace the same rolling rays: nearer the rolling reference than the global one.
TEST(RollingShutter, TheRefinersFollowTheReadout) {
  const Scene scene = rolled(testing::wheel_scene(5.5), "top-to-bottom", 1);
  const Shutter instant = Shutter::from_angle(0);
  const Image exact = render_frame(scene, 3, {.integrator = "exact", .shutter = instant});
  const Image global =
      render_frame(testing::wheel_scene(5.5), 3, {.integrator = "exact", .shutter = instant});
  for (const std::string refiner : {"corners", "progressive"}) {
    const Image refined =
        render_frame(scene, 3, {.integrator = "adaptive", .shutter = instant, .refiner = refiner});
    EXPECT_LT(frame_error(refined, exact).rmse, 0.2 * frame_error(global, exact).rmse) << refiner;
  }
}

TEST(RollingShutter, BadReadoutsAreInputErrorsNamingTheKey) {
  testing::TempDir dir;
  const std::string wheel = testing::source_path("scenes/spinning_wheel.toml");
  auto scene_with = [&](const std::string& name, const std::string& camera_lines) {
    std::ofstream(dir / name) << "[camera]\n" << camera_lines << "\n[[wheel]]\n";
    return dir / name;
  };
  testing::expect_refused(
      "render " + scene_with("a.toml", "rolling_shutter = \"top-to-botom\"\nrolling_duration = 1") +
          " -o " + dir / "x.png",
      "did you mean top-to-bottom?");
  testing::expect_refused("render " + scene_with("b.toml", "rolling_shutter = \"top-to-bottom\"") +
                              " -o " + dir / "x.png",
                          "b.toml:2:19: camera.rolling_shutter: needs rolling_duration");
  testing::expect_refused(
      "render " +
          scene_with("c.toml", "rolling_shutter = \"top-to-bottom\"\nrolling_duration = 1.5") +
          " -o " + dir / "x.png",
      "camera.rolling_duration");
  testing::expect_refused(
      "render " + scene_with("d.toml", "rolling_duration = 0.5") + " -o " + dir / "x.png",
      "rolling_duration needs rolling_shutter");
  testing::expect_refused("render " + wheel + " --rolling-duration 0.5 -o " + dir / "x.png",
                          "--rolling-duration needs --rolling-shutter");
  testing::expect_refused(
      "render " + wheel + " --rolling-shutter top-to-bottom -o " + dir / "x.png",
      "needs --rolling-duration");
  testing::expect_refused("render " + wheel + " --rolling-shutter sideways -o " + dir / "x.png",
                          "--rolling-shutter");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

}  // namespace
}  // namespace shutter
