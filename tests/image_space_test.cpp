// The image-space methods people use instead of supersampling, --integrator vector-blur and
// taa: first where each is right (a uniformly translating edge; a still scene), then where
// each fails and supersampling does not (docs/alternatives.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/image_metrics.h"
#include "analysis/wheel_analyser.h"
#include "io/image_file.h"
#include "objects/fence.h"
#include "objects/scene_loader.h"
#include "render/embree_device.h"
#include "render/integrator_registry.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

// A scene's geometry, and frames of it from any integrator.
struct Rig {
  Scene scene;
  EmbreeDevice device;
  SceneGeometry geometry;
  explicit Rig(Scene s) : scene(std::move(s)), geometry(device, scene) {}

  struct Method {
    std::string integrator;
    int spp = 16;
    double blend = 0.1;
  };
  // Frames first..last at `shutter_angle`, rendered in order by one integrator.
  std::vector<Image> frames(const Method& m, double shutter_angle, std::int64_t first,
                            std::int64_t last) const {
    const auto pattern = make_pattern({.name = "sobol", .dims = 3});
    const auto box = make_filter("box");
    const IntegratorSetup setup{.geometry = geometry,
                                .pattern = *pattern,
                                .filter = *box,
                                .settings = {.width = scene.camera.width,
                                             .height = scene.camera.height,
                                             .samples_per_pixel = m.spp,
                                             .seed = 5,
                                             .shutter = Shutter::from_angle(shutter_angle)},
                                .taa_blend = m.blend};
    const auto integrator = make_integrator(m.integrator, setup);
    std::vector<Image> out;
    for (std::int64_t f = first; f <= last; ++f) out.push_back(integrator->render(f));
    return out;
  }
  Image frame(const Method& m, double shutter_angle, std::int64_t f) const {
    return frames(m, shutter_angle, f, f).front();
  }
};

const Rig::Method exact{.integrator = "exact"};

// Columns [x0, x1) of an image: what a test measures away from the film's borders, where
// vector blur cannot know what moves in from outside the frame.
Image columns(const Image& image, int x0, int x1) {
  Image out(x1 - x0, image.height());
  for (int y = 0; y < image.height(); ++y) {
    for (int x = x0; x < x1; ++x) out.at(x - x0, y) = image.at(x, y);
  }
  return out;
}

double rmse(const Image& a, const Image& b) {
  return frame_error(a, b).rmse;
}

// Mean RMSE of a sequence against its reference.
double mean_rmse(const std::vector<Image>& a, const std::vector<Image>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += rmse(a[i], b[i]);
  return sum / static_cast<double>(a.size());
}

// An orthographic fence seen from the front, its pickets filling the film from top to bottom:
// vertical edges sliding sideways at `speed` units a second, 128 pixels a unit at 24 fps.
Scene front_fence(double speed) {
  return parse_scene(R"(
background = [0.1, 0.1, 0.1]
[camera]
type = "orthographic"
resolution = [256, 32]
center = [0.0, 0.5]
height = 0.25
[animation]
fps = 24
frames = 4
[[fence]]
pickets = 200
picket_width = 0.05
spacing = 0.13
height = 1.0
origin = [-10.0, 0.0, 0.0]
direction = [1.0, 0.0, 0.0]
color = [0.9, 0.9, 0.9]
velocity = )" + std::to_string(speed) +
                         "\n",
                     "front-fence");
}

// The case vector blur is right for: a uniformly translating straight edge, blurred along
// its motion. The sharp frame's pixels are box-filtered and read back bilinearly, which adds
// an error of about an eighth of the edge's contrast over the blur's length in pixels beside
// each edge, so the match tightens as the blur lengthens: at 51 pixels of travel (a 360°
// shutter at 9.6 units a second) it is within 1e-3 RMSE of the exact blur, at 13 pixels
// within 4e-3, away from the film's borders by more than the blur reaches.
TEST(VectorBlur, AUniformlyTranslatingEdgeIsBlurredAsTheExactReferenceIs) {
  double previous = 1;
  for (const auto& [speed, bound] : {std::pair{2.4, 4e-3}, std::pair{9.6, 1e-3}}) {
    const Rig fence(front_fence(speed));
    const Image blurred = fence.frame({.integrator = "vector-blur", .spp = 256}, 360, 1);
    const Image reference = fence.frame(exact, 360, 1);
    const double error = rmse(columns(blurred, 48, 208), columns(reference, 48, 208));
    EXPECT_LT(error, bound) << speed << " units/s";
    EXPECT_LT(error, 0.5 * previous) << speed << " units/s: the longer blur matches closer";
    previous = error;
  }
}

// A closed shutter leaves nothing to blur: vector blur is the sharp frame it starts from.
TEST(VectorBlur, AClosedShutterGivesTheSharpFrame) {
  const Rig fence(front_fence(2.4));
  EXPECT_EQ(fence.frame({.integrator = "vector-blur", .spp = 4}, 0, 1),
            fence.frame({.integrator = "pattern", .spp = 4}, 0, 1));
}

// The benchmark wheel's shape, 96x72, turning at `speed` revolutions a second.
Scene wheel_scene(double speed) {
  return parse_scene(R"(
background = [0.05, 0.05, 0.05]
[camera]
type = "orthographic"
resolution = [96, 72]
center = [0.0, 0.0]
height = 2.0
[animation]
fps = 24
frames = 64
[[wheel]]
center = [0.0, 0.0]
radius = 0.9
spokes = 8
spoke_width = 0.036
rim_color = [1.0, 1.0, 1.0]
spoke_color = [1.0, 1.0, 1.0]
hub_color = [1.0, 1.0, 1.0]
speed = )" + std::to_string(speed) +
                         "\n",
                     "wheel");
}

// TAA of a still scene: nothing moves, so the history at a pixel is the exponential average of
// the pixel's jittered samples, and as the jitter repeats every 8 frames the change from one
// cycle to the next shrinks by (1 − α)^8 a cycle, the blend's prediction (0.43 at α = 0.1; the
// neighbourhood clamp can only shrink it further). It converges to a supersampled image: its
// error against 1024 samples a pixel falls to below half a single sample's.
TEST(Taa, AStillSceneConvergesAsTheBlendPredicts) {
  const Rig wheel(wheel_scene(0));
  const std::vector<Image> taa = wheel.frames({.integrator = "taa", .spp = 1}, 0, 0, 48);
  const Image reference = wheel.frame({.integrator = "pattern", .spp = 1024}, 0, 0);
  const double predicted = std::pow(1 - 0.1, 8);  // the default blend
  for (int cycle = 2; cycle <= 4; ++cycle) {
    const double step = rmse(taa[8 * (cycle + 1)], taa[8 * cycle]);
    const double before = rmse(taa[8 * cycle], taa[8 * (cycle - 1)]);
    EXPECT_NEAR(step / before, predicted, 0.03) << "cycle " << cycle;
  }
  EXPECT_LT(rmse(taa.back(), reference), 0.5 * rmse(taa.front(), reference));
}

// A frame's history starts at frame 0 whatever range is asked for, so a frame rendered alone
// is the frame rendered in sequence, bit for bit (the guarantee Slurm shards and --resume
// rely on).
TEST(Taa, AFrameIsTheSameAloneAndInSequence) {
  const Rig wheel(parse_scene(R"(
[camera]
type = "orthographic"
resolution = [48, 32]
height = 2.4
[animation]
fps = 24
frames = 8
[[wheel]]
speed = 1.5
)",
                              "turning-wheel"));
  const Rig::Method taa{.integrator = "taa", .spp = 1};
  EXPECT_EQ(wheel.frame(taa, 0, 6), wheel.frames(taa, 0, 0, 6).back());
  EXPECT_EQ(wheel.frame(taa, 0, 6), wheel.frames(taa, 0, 5, 6).back());
}

// Through the command line as a Slurm shard or a --resume runs them: a range of frames on one
// thread is bit for bit the same frames of a longer run on two.
TEST(ImageSpace, FramesAreTheSameForAnyThreadCountAndRange) {
  testing::TempDir dir;
  const std::string scene = testing::source_path("scenes/wagon_wheel.toml");
  for (const std::string integrator : {"vector-blur", "taa"}) {
    const std::string common = " --integrator " + integrator +
                               " --resolution 80x45 --spp 2 --shutter-angle 270 --seed 9 -q ";
    auto r = testing::run_shutter("render " + scene + common + "--frames 3-5 --threads 1 -o " +
                                  (dir / (integrator + "_part_%04d.exr")));
    ASSERT_EQ(r.status, 0) << r.output;
    r = testing::run_shutter("render " + scene + common + "--frames 0-5 --threads 2 -o " +
                             (dir / (integrator + "_all_%04d.exr")));
    ASSERT_EQ(r.status, 0) << r.output;
    for (int f = 3; f <= 5; ++f) {
      char name[32];
      std::snprintf(name, sizeof name, "_%04d.exr", f);
      EXPECT_TRUE(read_image(dir / (integrator + "_part" + name)) ==
                  read_image(dir / (integrator + "_all" + name)))
          << integrator << " frame " << f;
    }
  }
}

// What they cannot render is refused before anything is written, with the reason.
TEST(ImageSpace, RefusesWhatItCannotRenderWithTheReason) {
  testing::TempDir dir;
  const std::string wheel =
      testing::source_path("scenes/wagon_wheel.toml") + " --frames 1 -o " + (dir / "out_%04d.exr");
  testing::expect_refused("render " + wheel + " --integrator vector-blur --shutter-shape tent",
                          "--shutter-shape box");
  testing::expect_refused(
      "render " + wheel +
          " --integrator taa --rolling-shutter top-to-bottom --rolling-duration 0.5",
      "rolling readout");
  testing::expect_refused("render " + wheel + " --integrator taa --passes cryptomatte",
                          "sharp instant");
  testing::expect_refused("render " + wheel + " --integrator taa --taa-blend 0", "--taa-blend");
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// Where each fails, against supersampling at about the same cost or less.

// Vector blur draws each point's motion as the straight line through where it was and will be
// (the chord of its arc). On a turning wheel the arc leaves the chord further as the wheel
// turns more a frame: at 45° a frame its error against exact is three times that at 5°, and
// three times 16 samples a pixel's, while 16 samples keep theirs.
TEST(Stability, VectorBlurOfATurningWheelErrsMoreAsItTurnsFurtherAFrame) {
  double slow_error = 0, slow_supersampled = 0;
  for (const double degrees_per_frame : {5.0, 45.0}) {
    const Rig turning(wheel_scene(degrees_per_frame / 360 * 24));
    const Image reference = turning.frame(exact, 360, 1);
    const double blurred =
        rmse(turning.frame({.integrator = "vector-blur", .spp = 16}, 360, 1), reference);
    const double supersampled =
        rmse(turning.frame({.integrator = "pattern", .spp = 16}, 360, 1), reference);
    if (degrees_per_frame == 5) {
      slow_error = blurred;
      slow_supersampled = supersampled;
      continue;
    }
    EXPECT_GT(blurred, 2.5 * slow_error);
    EXPECT_GT(blurred, 2.5 * supersampled);
    EXPECT_LT(supersampled, 2 * slow_supersampled);
  }
}

// At a frozen speed (3 rev/s: the 8 spokes turn one spacing a frame at 24 fps) the spokes look
// the same every frame, and TAA's reprojection finds a spoke where it looks for one, so its
// history settles on sharp, still spokes: steady, and wrong, for the 360° shutter blurs them
// into an even grey. The spokes' contrast (the 8th angular harmonic) says it: TAA shows them
// plainly, frame after frame at the same phase, where the exact frame and 4 samples a pixel
// show a tenth of that contrast or less.
TEST(Stability, TaaAtAFrozenSpeedSettlesOnAWrongSteadyImage) {
  const Rig frozen(wheel_scene(3));
  const WheelRing ring = ring_for_wheel(frozen.scene, 0, 96, 72);
  const std::vector<Image> taa = frozen.frames({.integrator = "taa", .spp = 1}, 360, 0, 24);
  const SpokeMeasurement last = measure_spokes(taa[24], ring);
  const SpokeMeasurement before = measure_spokes(taa[23], ring);
  EXPECT_TRUE(last.readable()) << last.contrast << " against noise " << last.noise_contrast;
  EXPECT_NEAR(last.phase, before.phase, 0.02) << "steady";
  for (const Rig::Method& m : {exact, Rig::Method{.integrator = "pattern", .spp = 4}}) {
    const SpokeMeasurement truth = measure_spokes(frozen.frame(m, 360, 24), ring);
    EXPECT_LT(truth.contrast, 0.1 * last.contrast) << m.integrator;
  }
}

Scene picket_fence(double velocity) {
  Scene scene = load_scene(testing::source_path("scenes/picket_fence.toml"));
  scene.camera.width = 160;
  scene.camera.height = 90;
  scene.object<Fence>(0).velocity = velocity;
  return scene;
}

// The picket fence's far pickets are thinner than a pixel, so a 3x3 block of single samples
// often holds none of them, and TAA's neighbourhood clamp throws away the history that had
// them: whether the fence slides or stands still, TAA's error after 16 frames stays at three
// times that of 8 samples a pixel (what its cycle of 8 jitters would give a history that
// kept them), and it no longer falls from one 8-frame cycle to the next.
TEST(Stability, TaaLosesThinPicketsToItsNeighbourhoodClamp) {
  for (const double velocity : {0.0, 1.104}) {
    const Rig fence(picket_fence(velocity));
    const std::vector<Image> taa = fence.frames({.integrator = "taa", .spp = 1}, 0, 0, 23);
    const std::vector<Image> reference = fence.frames(exact, 0, 8, 23);
    const std::vector<Image> supersampled =
        fence.frames({.integrator = "pattern", .spp = 8}, 0, 16, 23);
    const std::vector<Image> second_cycle(taa.begin() + 8, taa.begin() + 16);
    const std::vector<Image> third_cycle(taa.begin() + 16, taa.end());
    const std::vector<Image> reference_second(reference.begin(), reference.begin() + 8);
    const std::vector<Image> reference_third(reference.begin() + 8, reference.end());
    const double settled = mean_rmse(third_cycle, reference_third);
    EXPECT_GT(settled, 2.5 * mean_rmse(supersampled, reference_third)) << velocity;
    EXPECT_GT(settled, 0.85 * mean_rmse(second_cycle, reference_second)) << velocity;
  }
}

// TAA reads its history bilinearly wherever the image moves by a fraction of a pixel, and each
// frame's reading blurs it a little more: on a checkerboard sliding at a thirtieth of a pixel
// a frame its error is 1.6 times what it is on the board standing still, where supersampling's
// is the same.
TEST(Stability, TaaBlursASlowlySlidingCheckerboard) {
  double still_taa = 0, still_supersampled = 0;
  for (const double velocity : {0.0, 0.02}) {
    const Rig board(parse_scene(R"(
background = [0.55, 0.7, 0.9]
[camera]
type = "pinhole"
resolution = [96, 64]
position = [0.0, 2.0, 0.0]
look_at = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
fov = 50
velocity = [)" + std::to_string(velocity) +
                                    R"(, 0.0, 0.0]
[animation]
fps = 24
frames = 32
[[checkerboard]]
check_size = 0.2
color_a = [0.05, 0.05, 0.05]
color_b = [0.95, 0.95, 0.95]
)",
                                "sliding-board"));
    const std::vector<Image> taa = board.frames({.integrator = "taa", .spp = 1}, 0, 0, 31);
    const std::vector<Image> settled(taa.begin() + 16, taa.end());
    const std::vector<Image> reference =
        board.frames({.integrator = "pattern", .spp = 256}, 0, 16, 31);
    const double taa_error = mean_rmse(settled, reference);
    const double supersampled =
        mean_rmse(board.frames({.integrator = "pattern", .spp = 2}, 0, 16, 31), reference);
    if (velocity == 0) {
      still_taa = taa_error;
      still_supersampled = supersampled;
      continue;
    }
    EXPECT_GT(taa_error, 1.6 * still_taa);
    EXPECT_NEAR(supersampled, still_supersampled, 0.1 * still_supersampled);
  }
}

}  // namespace
}  // namespace shutter
