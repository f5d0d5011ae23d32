#include "objects/wheel.h"
#include "render/exact_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/image_metrics.h"
#include "core/error.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
#include "objects/scene_loader.h"
#include "test_support.h"

namespace shutter {
namespace {

Image exact(const Scene& scene, double angle, std::int64_t frame = 0, double tolerance = 1e-5) {
  BoxFilter box;
  return ExactRenderer(scene, scene.camera.width, scene.camera.height, Shutter::from_angle(angle),
                       box, tolerance)
      .render(frame);
}

Image sampled(const Scene& scene, double angle, int spp, std::int64_t frame = 0) {
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = "sobol", .dims = 3});
  BoxFilter box;
  return FrameRenderer(geometry, *pattern, box,
                       {.width = scene.camera.width,
                        .height = scene.camera.height,
                        .samples_per_pixel = spp,
                        .seed = 3,
                        .shutter = Shutter::from_angle(angle)})
      .render(frame);
}

double sum_of(const Image& image) {
  double s = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) s += image.at(x, y).r;
  }
  return s;
}

double wheel_area(const Wheel& w) {
  return std::numbers::pi * w.hub_radius * w.hub_radius +
         std::numbers::pi * (w.radius * w.radius - w.rim_inner_radius() * w.rim_inner_radius()) +
         w.spokes * w.spoke_width * (w.spoke_outer_x() - w.hub_radius);
}

// Every pixel is the fraction of its square that the wheel covers, so summed over the image
// and scaled by a pixel's world area they give the wheel's area: hub + rim + spoke rectangles.
// Wide spokes reach their outer corners well beyond spoke_outer_x, the distance along their
// axis: the pixels out there must still see them.
TEST(ExactRenderer, PixelAreasSumToTheWheelsArea) {
  struct Spokes {
    int count;
    double width, hub_radius;
  };
  for (const Spokes s : {Spokes{8, 0.08, 0.15}, Spokes{1, 1.0, 0.01}, Spokes{3, 0.987, 0.3}}) {
    Scene scene = testing::wheel_scene(0.8, 160, 90);
    Wheel& w = scene.object<Wheel>(0);
    w.spokes = s.count;
    w.spoke_width = s.width;
    w.hub_radius = s.hub_radius;
    const double pixel = 2.4 / 90;
    for (std::int64_t frame : {0, 3}) {
      EXPECT_NEAR(sum_of(exact(scene, 0, frame)) * pixel * pixel, wheel_area(w), 1e-6)
          << s.count << " spokes " << s.width << " wide, frame " << frame;
    }
  }
}

// The same wide spokes, turning under an open shutter, against many samples of each pixel.
TEST(ExactRenderer, WideSpokesAgreeWithManySamples) {
  Scene scene = testing::wheel_scene(1.1, 64, 36);
  Wheel& w = scene.object<Wheel>(0);
  w.spokes = 3;
  w.spoke_width = 0.987;
  w.hub_radius = 0.3;
  const FrameError e = frame_error(exact(scene, 360, 2), sampled(scene, 360, 1024, 2));
  EXPECT_LT(e.rmse, 0.006);
}

TEST(ExactRenderer, InstantaneousExactIsTheAreaAtThatInstant) {
  const Scene scene = testing::wheel_scene(0.8, 64, 37);
  const Image image = exact(scene, 0);
  // Inside a spoke (see the motion-blur test's geometry), between spokes, on the hub.
  EXPECT_FLOAT_EQ(image.at(44, 18).r, 1.0f);
  EXPECT_FLOAT_EQ(image.at(44, 14).r, 0.0f);
  EXPECT_FLOAT_EQ(image.at(32, 18).r, 1.0f);
  // A pixel cut by the spoke's edge is partly covered, exactly as the rectangle says: the
  // spoke along +x spans y in [-0.04, 0.04]; row 17 spans y in [0.0324, 0.0973].
  const double pixel = 2.4 / 37, top = 1.2 - 17 * pixel;
  const double covered = (0.04 - (top - pixel)) / pixel;
  EXPECT_NEAR(image.at(44, 17).r, covered, 1e-6);
}

TEST(ExactRenderer, TurningByOneSpokeSpacingGivesTheSameOpenShutterFrame) {
  Scene a = testing::wheel_scene(1.1, 64, 36);
  Scene b = a;
  b.object<Wheel>(0).phase_degrees = 360.0 / b.object<Wheel>(0).spokes;
  const FrameError e = frame_error(exact(a, 360, 2), exact(b, 360, 2));
  EXPECT_LT(std::sqrt(e.mse), 1e-6);
  double worst = 0;
  const Image ia = exact(a, 360, 2), ib = exact(b, 360, 2);
  for (int y = 0; y < 36; ++y) {
    for (int x = 0; x < 64; ++x)
      worst = std::max(worst, double(std::abs(ia.at(x, y).r - ib.at(x, y).r)));
  }
  EXPECT_LT(worst, 1e-6);
}

// At F/k rev/s a 360° shutter sees the spokes turn exactly one spacing, so each point is
// covered for the fraction 2k·asin(w/2ρ)/2π of the time: the quadrature must reproduce that.
TEST(ExactRenderer, OpenShutterMatchesTheRadialTimeAverage) {
  const Scene scene = testing::wheel_scene(24.0 / 8, 64, 36);
  const Wheel& w = scene.object<Wheel>(0);
  const Image image = exact(scene, 360);
  const double pixel = 2.4 / 36, left = -32 * pixel, top = 1.2;
  for (auto [px, py] :
       {std::pair{39, 17}, std::pair{24, 12}, std::pair{36, 9}, std::pair{28, 14}}) {
    double expected = 0;
    const int n = 400;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const double rho =
            std::hypot(left + (px + (a + 0.5) / n) * pixel, top - (py + (b + 0.5) / n) * pixel);
        expected += w.spokes * 2 * std::asin(0.5 * w.spoke_width / rho) / (2 * std::numbers::pi);
      }
    }
    EXPECT_NEAR(image.at(px, py).r, expected / (n * n), 2e-5) << px << "," << py;
  }
}

// The stated tolerance holds: no pixel at the default 1e-5 strays further than that from a frame
// integrated a hundred thousand times more tightly: the fast accelerating wagon wheel, the
// shipped fence, and a fence whose pickets pass the camera.
// A fence running past a pinhole camera: pickets straddle the camera's plane, where their
// projection is unbounded and the renderer estimates their motion.
const char* const fence_past_the_camera = R"(
[camera]
type = "pinhole"
resolution = [96, 54]
position = [0.0, 0.9, 2.0]
look_at = [-1.2, 0.6, -6.0]
fov = 50
[animation]
fps = 24
frames = 48
[[fence]]
pickets = 200
picket_width = 0.06
spacing = 0.15
origin = [-1.3, 0.0, 3.0]
direction = [0.0, 0.0, -1.0]
velocity = 3.3
)";

TEST(ExactRenderer, MeetsItsStatedTolerance) {
  struct Case {
    Scene scene;
    std::int64_t frame;
  };
  const std::vector<Case> cases{
      {load_scene(testing::source_path("scenes/wagon_wheel.toml")), 100},
      {load_scene(testing::source_path("scenes/picket_fence.toml")), 20},
      {parse_scene(fence_past_the_camera, "fence past the camera"), 5}};
  for (const Case& c : cases) {
    for (double angle : {360.0, 180.0}) {
      SCOPED_TRACE(c.scene.source);
      BoxFilter box;
      auto render = [&](double tolerance) {
        return ExactRenderer(c.scene, 96, 54, Shutter::from_angle(angle), box, tolerance)
            .render(c.frame);
      };
      const Image loose = render(1e-5), tight = render(1e-10);
      double worst = 0;
      for (int y = 0; y < 54; ++y) {
        for (int x = 0; x < 96; ++x) {
          worst = std::max(worst, double(std::abs(loose.at(x, y).r - tight.at(x, y).r)));
        }
      }
      EXPECT_LT(worst, 1e-5) << "shutter " << angle;
    }
  }
}

// The spokes' area is integrated only over the windows of time in which a spoke can reach a
// pixel; with the camera moving the pixel's angle moves too and the whole exposure is
// integrated. A camera creeping at 1e-9 units a second therefore renders the same frame
// without windows: if a window missed an instant a spoke touches the pixel, the two would
// differ by more than their tolerances. The wagon wheel speeds up fast (its windows widen for
// the angle's curvature), under a global shutter and a rolling one (each line's own windows).
TEST(ExactRenderer, SpokeWindowsHoldEveryInstantASpokeReachesThePixel) {
  for (const bool rolling : {false, true}) {
    Scene scene = load_scene(testing::source_path("scenes/wagon_wheel.toml"));
    // From rest to 200 turns a second over the 5 s animation: by frame 10 the angle's bend over
    // one exposure is more than the windows' own margin.
    scene.object<Wheel>(0).speed_end = 200;
    if (rolling) scene.camera.readout = {.order = "top-to-bottom", .skew = 0.5};
    Scene creeping = scene;
    creeping.camera.velocity = {1e-9, 0, 0};
    for (double angle : {360.0, 180.0}) {
      SCOPED_TRACE(::testing::Message() << "rolling " << rolling << ", shutter " << angle);
      BoxFilter box;
      const Image windowed = ExactRenderer(scene, 48, 27, Shutter::from_angle(angle), box)
                                 .render(10);
      const Image whole = ExactRenderer(creeping, 48, 27, Shutter::from_angle(angle), box)
                              .render(10);
      double worst = 0;
      for (int y = 0; y < 27; ++y) {
        for (int x = 0; x < 48; ++x) {
          worst = std::max(worst, double(std::abs(windowed.at(x, y).r - whole.at(x, y).r)));
        }
      }
      EXPECT_LT(worst, 2e-5);
    }
  }
}

double rmse(const Image& a, const Image& b) {
  return frame_error(a, b).rmse;
}

// The two ways to the same integral agree: analytic areas, and 65,536 space-time samples.
class CrossValidation : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossValidation, ExactAgreesWithHighSampleCounts) {
  Scene scene;
  if (GetParam() == "wheel") {
    scene = testing::wheel_scene(2.2, 64, 36);
    scene.object<Wheel>(0).spoke_color = {0.9f, 0.5f, 0.2f};
    scene.background = {0.1f, 0.2f, 0.3f};
  } else {
    scene = load_scene(testing::source_path("scenes/picket_fence.toml"));
    scene.camera.width = 64;
    scene.camera.height = 36;
  }
  const Image reference = exact(scene, 360, 5);
  const double dense = rmse(sampled(scene, 360, 65536, 5), reference);
  EXPECT_LE(dense, 2e-3);
  const double at256 = rmse(sampled(scene, 360, 256, 5), reference);
  const double at4096 = rmse(sampled(scene, 360, 4096, 5), reference);
  EXPECT_GT(at256, 3 * at4096) << at256 << " " << at4096;  // 16x the samples: at least n^-0.4
  EXPECT_GT(at4096, dense);
}

INSTANTIATE_TEST_SUITE_P(Scenes, CrossValidation, ::testing::Values("wheel", "fence"));

TEST(ExactRenderer, RefusesWhatItCannotDoAndSaysWhatToDoInstead) {
  BoxFilter box;
  TentFilter tent;
  const Scene checker = load_scene(testing::source_path("scenes/checkerboard.toml"));
  try {
    ExactRenderer(checker, 64, 36, Shutter::from_angle(0), box);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkerboard"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("--spp 65536"), std::string::npos);
  }
  const Scene wheel = testing::wheel_scene(1);
  EXPECT_THROW(ExactRenderer(wheel, 64, 36, Shutter::from_angle(0), tent), InputError);
  EXPECT_NO_THROW(ExactRenderer(wheel, 64, 36, Shutter::from_angle(0), box));
}

}  // namespace
}  // namespace shutter
