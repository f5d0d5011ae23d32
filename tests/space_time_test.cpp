// Space-time sampling shaped to motion (issue 18): the strata the model asks for, every pattern
// unbiased under them, each pixel's motion from the scene, and the gain the model predicts.
#include "sampling/space_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "analysis/image_metrics.h"
#include "core/hash.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"
#include "render/exact_renderer.h"
#include "render/frame_renderer.h"
#include "render/pixel_motion_field.h"
#include "sampling/motion_shaped_pattern.h"
#include "sampling/moving_bar.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

std::tuple<std::size_t, std::size_t, std::size_t> grid(const Strata& s) {
  return {s.nx, s.ny, s.nt};
}

// A pixel moving at `speed` in no known direction.
PixelMotion moving_at(double speed) {
  return {.slowest = speed, .fastest = speed};
}

TEST(SpaceTime, StrataFollowTheSpeedAndHeading) {
  EXPECT_EQ(grid(motion_strata(64, {})), std::tuple(8u, 8u, 1u));  // still: space alone
  EXPECT_EQ(grid(motion_strata(64, moving_at(1))), std::tuple(4u, 4u, 4u));
  EXPECT_EQ(grid(motion_strata(64, moving_at(4))), std::tuple(2u, 2u, 16u));
  EXPECT_EQ(grid(motion_strata(64, moving_at(49))), std::tuple(1u, 1u, 64u));  // time alone
  EXPECT_EQ(grid(motion_strata(16, moving_at(1))), std::tuple(2u, 2u, 4u));
  // Moving along x, its edges run along y: strata in y would cut none of them.
  const PixelMotion along_x{.slowest = 2, .fastest = 2, .heading_x = 1, .heading_y = 0};
  EXPECT_EQ(grid(motion_strata(64, along_x)), std::tuple(8u, 1u, 8u));
  for (std::size_t n : {1u, 2u, 7u, 12u, 48u, 100u}) {
    for (double speed : {0.0, 0.3, 2.0, 9.0, 300.0}) {
      EXPECT_EQ(motion_strata(n, moving_at(speed)).count(), n) << n << " at " << speed;
    }
  }
}

// Every stratum of the shaped grid holds exactly one of the pixel's points.
TEST(SpaceTime, ShapedJitteredPutsOnePointInEachStratum) {
  const auto pattern = make_pattern({.name = "jittered", .space_time = SpaceTime::Motion});
  std::vector<SamplePoint> points(64);
  for (double speed : {0.0, 1.0, 4.0, 49.0}) {
    const PixelMotion motion = moving_at(speed);
    const Strata s = motion_strata(64, motion);
    for (std::uint64_t key : {1u, 2u, 3u}) {
      ASSERT_EQ(pattern->generate_moving(key, motion, points), 64u);
      std::map<std::tuple<int, int, int>, int> cells;
      for (const SamplePoint& p : points) {
        ++cells[{static_cast<int>(p.x * s.nx), static_cast<int>(p.y * s.ny),
                 static_cast<int>(p.t * s.nt)}];
      }
      EXPECT_EQ(cells.size(), 64u) << "speed " << speed;
    }
  }
}

// For every pattern shaped to motion, the mean of a moving bar's estimate over many pixels is
// its exact value within 3σ, at every speed.
TEST(SpaceTime, EveryPatternIsUnbiasedUnderMotionShaping) {
  constexpr int trials = 2000;
  for (double speed : {0.0, 0.7, 4.0, 30.0}) {
    const MovingBar bar{.speed = speed};
    std::vector<BarTrial> bars;
    for (int k = 0; k < trials; ++k) bars.push_back(draw_bar(bar, pixel_key(7, 3, k, 0)));
    for (const std::string& name : patterns().names()) {
      const auto pattern = make_pattern({.name = name, .space_time = SpaceTime::Motion});
      std::vector<SamplePoint> points(16);
      double sum = 0, squares = 0;
      for (int k = 0; k < trials; ++k) {
        const PixelMotion motion = bar_motion(bar, bars[k]);
        const std::uint64_t key = pixel_key(8, 3, k, 1);
        std::size_t placed = 0;
        pattern->generate_moving_pixels({&key, 1}, {&motion, 1}, points, {&placed, 1});
        double estimate = 0;
        for (std::size_t i = 0; i < placed; ++i) estimate += bar_value(bar, bars[k], points[i]);
        const double error = estimate / static_cast<double>(placed) - bars[k].exact;
        sum += error;
        squares += error * error;
      }
      const double mean = sum / trials, sigma = std::sqrt(squares / trials - mean * mean);
      EXPECT_LT(std::abs(mean), 3 * sigma / std::sqrt(trials) + 1e-12) << name << " at " << speed;
    }
  }
}

// The moving-bar model at 64 points: shaped jittered strata beat both cubes and padding where
// content crosses a few domains per shutter, and are never more than 10% behind the better of
// them in MSE (5% in RMSE) at any speed.
TEST(SpaceTime, ShapedStrataBeatCubesAndPaddingWhereTheModelPredicts) {
  auto mse = [](SpaceTime mode, double speed) {
    const auto pattern = make_pattern({.name = "jittered", .space_time = mode});
    return moving_bar_mse(*pattern, {.speed = speed}, 64, 3000);
  };
  for (double speed : {0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 49.0}) {
    const double shaped = mse(SpaceTime::Motion, speed);
    const double best = std::min(mse(SpaceTime::Cube, speed), mse(SpaceTime::Padded, speed));
    EXPECT_LT(shaped, 1.1 * best) << "speed " << speed;
    if (speed >= 2 && speed <= 8) {
      EXPECT_GT(best, 1.44 * shaped) << "speed " << speed;
    }
  }
}

// Under an instantaneous shutter nothing moves during an exposure: the default shaping gives
// every pixel the cube's points, so the frame is bit-identical to --space-time cube's.
TEST(SpaceTime, AnInstantaneousShutterKeepsTheCubesPoints) {
  Scene scene = testing::wheel_scene(2.5, 48, 27);
  EmbreeDevice device;
  const SceneGeometry geometry(device, scene);
  const BoxFilter box;
  auto render = [&](SpaceTime mode) {
    const auto pattern = make_pattern({.name = "jittered", .space_time = mode});
    return FrameRenderer(geometry, *pattern, box,
                         {.width = 48,
                          .height = 27,
                          .samples_per_pixel = 16,
                          .seed = 4,
                          .shutter = Shutter::from_angle(0)})
        .render(3);
  };
  const Image motion = render(SpaceTime::Motion), cube = render(SpaceTime::Cube);
  EXPECT_EQ(frame_error(motion, cube).mse, 0.0);
}

// Each pixel's motion comes from the wheel in closed form: a pixel among the spokes moves at
// ω·ρ·(shutter time) across it, a pixel on the rim's inner edge, where spokes pass the still
// rim, is mixed, and one beyond the wheel still.
TEST(SpaceTime, PixelMotionFollowsTheWheel) {
  const Scene scene = testing::wheel_scene(2.5, 640, 360);
  const Wheel& w = scene.object<Wheel>(0);
  const Camera film(scene.camera, 640, 360);
  const Shutter shutter = Shutter::from_angle(360);
  const PixelMotionField field(scene, film, shutter.interval_of(10, scene.frame_duration()), 0.5);
  const double pixels_per_unit = 360 / 2.4, rho = 0.5;
  const PixelMotion spokes = field.at(320 + static_cast<int>(rho * pixels_per_unit), 180, 1);
  const double expected = 2 * std::numbers::pi * 2.5 / 24 * (rho + 0.5 / pixels_per_unit) *
                          pixels_per_unit;  // at the pixel's centre
  EXPECT_NEAR(spokes.fastest, expected, 0.01 * expected);
  EXPECT_FALSE(spokes.mixed());
  const PixelMotion rim_edge =
      field.at(320 + static_cast<int>(w.rim_inner_radius() * pixels_per_unit), 180, 1);
  EXPECT_TRUE(rim_edge.mixed());
  EXPECT_TRUE(field.at(5, 5, 4).still());
}

// `--spp N` alone samples the way the bench finds best: Sobol' points, shaped to motion.
TEST(SpaceTime, TheCommandsDefaultToSobolShapedToMotion) {
  const testing::TempDir dir;
  const auto r = testing::run_shutter("render " + testing::source_path("scenes/wagon_wheel.toml") +
                                      " --frames 0 --spp 4 " + "--resolution 32x18 -q -o " +
                                      (dir / "f_%d.exr") + " --stats " + (dir / "s.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string stats = testing::read_file(dir / "s.json");
  EXPECT_NE(stats.find("\"pattern\": \"sobol\""), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"space_time\": \"motion\""), std::string::npos) << stats;
}

}  // namespace
}  // namespace shutter
