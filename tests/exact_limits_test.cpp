// The exact reference at its limits (issue 24): objects that may overlap are refused, not
// summed, and an exposure spanning thousands of turns integrates to the rotational average.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "analysis/image_metrics.h"
#include "core/error.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"
#include "render/exact_renderer.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

Image exact_at(const Scene& scene, std::int64_t frame, double angle = 360) {
  const BoxFilter box;
  return ExactRenderer(scene, scene.camera.width, scene.camera.height, Shutter::from_angle(angle),
                       box)
      .render(frame);
}

Image sobol_at(const Scene& scene, std::int64_t frame, int spp) {
  EmbreeDevice device;
  const SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = "sobol", .dims = 3});
  const BoxFilter box;
  return FrameRenderer(geometry, *pattern, box,
                       {.width = scene.camera.width,
                        .height = scene.camera.height,
                        .samples_per_pixel = spp,
                        .seed = 5,
                        .shutter = Shutter::from_angle(360)})
      .render(frame);
}

double largest_red_difference(const Image& a, const Image& b) {
  double worst = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      worst = std::max(worst, double(std::abs(a.at(x, y).r - b.at(x, y).r)));
    }
  }
  return worst;
}

// The issue's two scenes: wheels side by side whose rims cross, and a fence in front of a
// wheel. Both render with samples; exact refuses them and names the two objects.
// Both scenes' camera: orthographic, 64x36, 24 fps.
constexpr const char* small_camera = R"(
[camera]
type = "orthographic"
resolution = [64, 36]
height = 2.4
[animation]
fps = 24
)";

const std::string overlapping_wheels = std::string(small_camera) + R"(
[[wheel]]
center = [-0.4, 0]
radius = 0.9
speed = 1
[[wheel]]
center = [0.4, 0]
radius = 0.9
spokes = 5
speed = -2
)";

const std::string fence_before_wheel = std::string(small_camera) + R"(
[[fence]]
pickets = 12
picket_width = 0.1
spacing = 0.3
height = 1.5
origin = [%X%, -0.7, 0.5]
velocity = %V%
[[wheel]]
speed = 1.1
)";

std::string substituted(std::string text, const std::string& key, const std::string& value) {
  return text.replace(text.find(key), key.size(), value);
}

TEST(ExactLimits, ObjectsThatMayOverlapAreRefusedNamingThem) {
  const std::string fence =
      substituted(substituted(fence_before_wheel, "%X%", "-1.8"), "%V%", "0.4");
  for (const auto& [text, names] :
       {std::pair{overlapping_wheels, "wheel[0] and wheel[1]"}, std::pair{fence, "and fence[0]"}}) {
    const Scene scene = parse_scene(text, "overlap.toml");
    try {
      exact_at(scene, 0);
      ADD_FAILURE() << names;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("does not resolve which is in front"),
                std::string::npos);
    }
    EXPECT_GT(frame_error(sobol_at(scene, 0, 16), Image(64, 36)).rmse, 0.1);  // it renders
  }
}

// A fence that runs towards the wheel: while apart, exact agrees with 4096 Sobol' samples; the
// frame where they may meet is refused before any frame of the range is written.
TEST(ExactLimits, ObjectsApartAgreeWithSamplesAndARangeThatMeetsIsRefusedUpFront) {
  const std::string text = substituted(substituted(fence_before_wheel, "%X%", "-9"), "%V%", "24");
  const Scene scene = parse_scene(text, "approach.toml");
  for (std::int64_t frame : {0, 2}) {
    EXPECT_LT(frame_error(exact_at(scene, frame), sobol_at(scene, frame, 4096)).rmse, 0.002)
        << frame;
  }
  EXPECT_THROW(exact_at(scene, 4), InputError);

  const testing::TempDir dir;
  std::ofstream(dir / "approach.toml") << text;
  testing::expect_refused("render " + (dir / "approach.toml") +
                              " --integrator exact --shutter-angle 360 --frames 0-5 -q -o " +
                              (dir / "f_%d.exr"),
                          "frame 4: wheel[0] and fence[0] may cover the same part");
  EXPECT_FALSE(std::filesystem::exists(dir / "f_0.exr"));
}

// The fraction of the circle of radius rho that 8 spokes of width w cover, where each spoke is
// a whole rectangle at that radius: what a point there averages over a turn.
double spokes_turn_average(const Wheel& w, double rho) {
  return w.spokes * 2 * std::asin(0.5 * w.spoke_width / rho) / (2 * std::numbers::pi);
}

// 8192 turns in one exposure (1000 rev/s at 0.1220703125 fps), and 8192 and a third: every
// pixel between hub and rim is its region's rotational average, integrated here over a 64 x 64
// grid of each pixel, to within the share of a period the remainder can add.
TEST(ExactLimits, ThousandsOfTurnsPerExposureGiveTheRotationalAverage) {
  for (double fps : {0.1220703125, 1000 / 8192.34}) {
    Scene scene = testing::wheel_scene(1000, 64, 36);
    scene.animation.fps = fps;
    const Wheel& w = scene.object<Wheel>(0);
    const double pixel = 2.4 / 36, left = -32 * pixel, top = 1.2;
    for (std::int64_t frame : {0, 3}) {
      const Image image = exact_at(scene, frame);
      int checked = 0;
      for (int py = 0; py < 36; ++py) {
        for (int px = 0; px < 64; ++px) {
          const double rho_centre = std::hypot(left + (px + 0.5) * pixel, top - (py + 0.5) * pixel);
          const double margin = pixel;  // the pixel lies wholly inside the spokes' annulus
          if (rho_centre - margin < w.hub_radius + 0.1 || rho_centre + margin > w.spoke_outer_x()) {
            continue;
          }
          double expected = 0;
          constexpr int n = 64;
          for (int a = 0; a < n; ++a) {
            for (int b = 0; b < n; ++b) {
              expected += spokes_turn_average(w, std::hypot(left + (px + (a + 0.5) / n) * pixel,
                                                            top - (py + (b + 0.5) / n) * pixel));
            }
          }
          EXPECT_NEAR(image.at(px, py).r, expected / (n * n), 3e-5) << px << "," << py;
          ++checked;
        }
      }
      EXPECT_GT(checked, 300);
    }
  }
}

// Whole periods and the remainder add up to what quadrature over the whole exposure gives, at
// a speed where both are affordable (13 and a third spoke periods per exposure). A speed that
// ramps, however slightly, is not periodic and is integrated over the whole exposure.
TEST(ExactLimits, PeriodsAndRemainderAgreeWithQuadratureOverTheExposure) {
  Scene periodic = testing::wheel_scene(40, 64, 36);
  Scene ramped = periodic;
  ramped.object<Wheel>(0).speed_end = 40 * (1 + 1e-13);
  for (std::int64_t frame : {1, 5}) {
    EXPECT_LT(largest_red_difference(exact_at(periodic, frame), exact_at(ramped, frame)), 2e-5)
        << frame;
  }
}

// Thousands of pickets each crossing the film thousands of times in one exposure: the fence's
// work counts them, and the frame is refused at once rather than taking days.
TEST(ExactLimits, AFenceOfDaysIsRefusedWithItsEstimate) {
  const testing::TempDir dir;
  std::ofstream(dir / "fast_fence.toml")
      << "[camera]\ntype = \"orthographic\"\nresolution = [64, 36]\nheight = 2.4\n"
         "[[fence]]\npickets = 2000\nvelocity = 20000\norigin = [-1000, -0.5, 0]\n";
  testing::expect_refused("render " + (dir / "fast_fence.toml") +
                              " --integrator exact --shutter-angle 360 --frames 0 -q -o " +
                              (dir / "f_%d.exr"),
                          "frame 0: the exact integrator would compute some");
}

}  // namespace
}  // namespace shutter
