#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "analysis/fence_analyser.h"
#include "analysis/temporal_alias.h"
#include "analysis/wheel_analyser.h"
#include "io/image_file.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"
#include "render/exact_renderer.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

constexpr double fps = 24;
constexpr int spokes = 8;
constexpr double stationary = fps / spokes;  // F/k = 3 rev/s

TEST(TemporalAlias, PredictsTheWagonWheelSawtooth) {
  EXPECT_DOUBLE_EQ(apparent_wheel_speed(1.0, 8, 24), 1.0);     // below F/2k: faithful
  EXPECT_NEAR(apparent_wheel_speed(2.7, 8, 24), -0.3, 1e-12);  // just below F/k: backwards
  EXPECT_NEAR(apparent_wheel_speed(3.0, 8, 24), 0.0, 1e-12);   // F/k: frozen
  EXPECT_NEAR(apparent_wheel_speed(6.0, 8, 24), 0.0, 1e-12);   // 2F/k: frozen again
  EXPECT_NEAR(apparent_wheel_speed(3.3, 8, 24), 0.3, 1e-12);
  EXPECT_NEAR(apparent_pattern_shift(10, 9.2), -0.8, 1e-12);
  EXPECT_NEAR(apparent_pattern_shift(10, 3), 3, 1e-12);
}

// A pure k-th harmonic pattern turned by `angle`, on a ring of radii 5..40 around the centre.
Image harmonic_frame(double angle, double modulation) {
  Image image(96, 96);
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      const double dx = x + 0.5 - 48, dy = 48 - (y + 0.5);
      const double r = std::hypot(dx, dy), phi = std::atan2(dy, dx);
      const double v =
          r > 5 && r < 40 ? 0.5 + 0.5 * modulation * std::cos(spokes * (phi - angle)) : 0.5;
      image.at(x, y) = {float(v), float(v), float(v)};
    }
  }
  return image;
}

const WheelRing synthetic_ring{
    .center_x = 48, .center_y = 48, .inner_radius = 12, .outer_radius = 36, .spokes = spokes};

TEST(WheelAnalyser, RecoversAKnownRotationFromSyntheticFrames) {
  for (double speed : {0.5, -1.2, 0.01, -0.004, 1.45}) {
    WheelTracker tracker(synthetic_ring, fps);
    for (int frame = 0; frame < 5; ++frame) {
      const WheelMotion m =
          tracker.add(harmonic_frame(2 * std::numbers::pi * speed * frame / fps, 0.6));
      EXPECT_NEAR(m.spokes.contrast, 0.6, 0.02);
      if (frame > 0) {
        ASSERT_TRUE(m.apparent_speed);
        EXPECT_NEAR(*m.apparent_speed, speed, 0.01 * std::abs(speed)) << "speed " << speed;
      }
    }
  }
}

TEST(WheelAnalyser, ABlankRingHasNoContrast) {
  const SpokeMeasurement m = measure_spokes(harmonic_frame(0, 0), synthetic_ring);
  EXPECT_LT(m.contrast, 1e-6);
  EXPECT_LT(contrast_db(m.contrast), -100);
}

// The readout printed "seen -1.30 rev/s" beside a featureless disk: a spoke pattern is
// readable only above the noise the analyser measures beside its harmonic.
TEST(WheelAnalyser, ASpokePatternIsReadableOnlyAboveTheNoiseBesideIt) {
  auto with_noise = [](Image image, double amplitude) {
    std::uint64_t state = 12345;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const float n = static_cast<float>(amplitude * ((state >> 11) * 0x1.0p-53 - 0.5));
        image.at(x, y) = image.at(x, y) + Color{n, n, n};
      }
    }
    return image;
  };
  const SpokeMeasurement spokes =
      measure_spokes(with_noise(harmonic_frame(0.3, 0.2), 0.2), synthetic_ring);
  EXPECT_TRUE(spokes.readable()) << spokes.contrast << " " << spokes.noise_contrast;
  EXPECT_NEAR(spokes.contrast, 0.2, 0.03);
  const SpokeMeasurement blank =
      measure_spokes(with_noise(harmonic_frame(0, 0), 0.2), synthetic_ring);
  EXPECT_FALSE(blank.readable()) << blank.contrast << " " << blank.noise_contrast;
  EXPECT_GT(blank.noise_contrast, 0);
}

// Renders frames 0..frames-1 of a one-wheel scene at `speed` and measures them.
struct Measured {
  double apparent_speed = 0;  // mean over the frame steps
  double contrast = 0;        // mean over frames
};

Measured measure(double speed, double open, double close, ShutterShape shape, int spp,
                 const std::string& pattern_name, int frames = 6) {
  Scene scene = testing::wheel_scene(speed, 160, 90);
  scene.animation.frames = 48;
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = pattern_name, .dims = 3});
  BoxFilter box;
  FrameRenderer renderer(geometry, *pattern, box,
                         {.width = 160,
                          .height = 90,
                          .samples_per_pixel = spp,
                          .seed = 1,
                          .shutter = Shutter(open, close, shape)});
  const Wheel& w = scene.object<Wheel>(0);
  const double scale = 90 / 2.4;
  WheelTracker tracker({.center_x = 80,
                        .center_y = 45,
                        .inner_radius = 1.3 * w.hub_radius * scale,
                        .outer_radius = 0.9 * w.spoke_outer_x() * scale,
                        .spokes = w.spokes},
                       fps);
  Measured m;
  for (int f = 0; f < frames; ++f) {
    const WheelMotion motion = tracker.add(renderer.render(f + 10));
    m.contrast += motion.spokes.contrast / frames;
    if (motion.apparent_speed) m.apparent_speed += *motion.apparent_speed / (frames - 1);
  }
  return m;
}

Measured instantaneous(double speed) {
  return measure(speed, 0, 0, ShutterShape::Box, 1, "random");
}
Measured open_box(double speed) {
  return measure(speed, 0, 1, ShutterShape::Box, 64, "sobol");
}

TEST(WagonWheel, InstantaneousShutterTurnsBackwardsJustBelowTheFrozenSpeed) {
  const double speed = 0.9 * stationary;
  const double predicted = apparent_wheel_speed(speed, spokes, fps);
  ASSERT_LT(predicted, 0);
  EXPECT_NEAR(instantaneous(speed).apparent_speed, predicted, 0.05 * std::abs(predicted));
}

TEST(WagonWheel, InstantaneousShutterFreezesAtTheStationarySpeed) {
  const Measured m = instantaneous(stationary);
  EXPECT_LT(std::abs(m.apparent_speed), 0.01 * stationary);
  EXPECT_GT(m.contrast, 0.3);  // and the spokes are plainly visible
}

TEST(WagonWheel, OpenShutterBlursTheFrozenSpokesAway) {
  for (double speed : {stationary, 2 * stationary}) {
    const double still = contrast_db(instantaneous(speed).contrast);
    const double blurred = contrast_db(open_box(speed).contrast);
    EXPECT_LT(blurred, still - 20)
        << "speed " << speed << ": " << blurred << " vs " << still << " dB";
  }
}

TEST(WagonWheel, OpenShutterKeepsSlowMotionAndItsContrast) {
  const double speed = 0.1 * stationary;
  const Measured still = instantaneous(speed), blurred = open_box(speed);
  EXPECT_NEAR(blurred.apparent_speed, speed, 0.05 * speed);
  EXPECT_GT(contrast_db(blurred.contrast), contrast_db(still.contrast) - 3);
}

// At the first sidelobe of the box shutter's sinc (kω ≈ 1.43 F) a box exposure of one frame
// leaves −13 dB of alias; a tent over two frames (sinc²) leaves −26 dB.
TEST(WagonWheel, TentShutterOverTwoFramesSuppressesTheSidelobe) {
  const double speed = 1.4303 * stationary;
  const double box = contrast_db(measure(speed, 0, 1, ShutterShape::Box, 64, "sobol").contrast);
  const double tent =
      contrast_db(measure(speed, -0.5, 1.5, ShutterShape::Tent, 64, "sobol").contrast);
  EXPECT_LT(tent, box - 10) << "tent " << tent << " dB, box " << box << " dB";
}

TEST(FenceAnalyser, RecoversAShiftAndMeasuresFlicker) {
  auto stripes = [](double shift) {
    Image image(120, 20);
    for (int y = 0; y < 20; ++y) {
      for (int x = 0; x < 120; ++x) {
        const float v =
            0.5f + 0.4f * float(std::cos(2 * std::numbers::pi * (x + 0.5 - shift) / 12));
        image.at(x, y) = {v, v, v};
      }
    }
    return image;
  };
  FenceTracker tracker({.x0 = 0, .y0 = 0, .x1 = 120, .y1 = 20, .period = 12});
  for (int f = 0; f < 4; ++f) {
    const FenceMotion m = tracker.add(stripes(1.5 * f));
    if (f > 0) {
      EXPECT_NEAR(*m.apparent_shift, 1.5, 1e-6);
    }
  }
  EXPECT_LT(tracker.flicker(), 1e-6);  // whole periods in the window: a steady mean
}

// Flicker of a fence window against the exact reference: the RMS over frames of the change of
// the window's mean that the reference does not make (the fence recedes, so its true mean
// drifts). Frames 10-21: every picket is in front of the camera by then.
double fence_flicker(double angle, int spp, const std::string& pattern_name) {
  Scene scene = load_scene(testing::source_path("scenes/picket_fence.toml"));
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = pattern_name, .dims = 3});
  BoxFilter box;
  const Shutter shutter = Shutter::from_angle(angle);
  FrameRenderer renderer(
      geometry, *pattern, box,
      {.width = 160, .height = 90, .samples_per_pixel = spp, .seed = 2, .shutter = shutter});
  ExactRenderer reference(scene, 160, 90, shutter, box);
  const FenceWindow window{.x0 = 40, .y0 = 44, .x1 = 80, .y1 = 54, .period = 3};
  FenceTracker rendered(window), exact(window);
  double squared = 0;
  const int frames = 12;
  for (int f = 10; f < 10 + frames; ++f) {
    const auto a = rendered.add(renderer.render(f));
    const auto b = exact.add(reference.render(f));
    if (a.mean_change) squared += std::pow(*a.mean_change - *b.mean_change, 2);
  }
  return std::sqrt(squared / (frames - 1));
}

// What remains with the open shutter is the sampling noise of the window's mean, which falls
// with the sample count; the instantaneous shutter's flicker is alias, which does not.
TEST(PicketFence, OpenShutterWithJointSpaceTimeSamplesCutsFlickerTenfold) {
  const double strobing = fence_flicker(0, 1, "random");
  const double blurred = fence_flicker(360, 256, "jittered");
  EXPECT_GT(strobing, 10 * blurred) << strobing << " vs " << blurred;
  EXPECT_GT(strobing, 0.005);  // it does flicker
}

}  // namespace
}  // namespace shutter

namespace shutter {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// End to end through the command line: render a strobing wheel, analyse it against its scene,
// and caption it with a live readout.
TEST(AnalyzeCommand, MeasuresARenderedVideoAgainstItsScene) {
  testing::TempDir dir;
  const std::string scene = testing::source_path("scenes/wagon_wheel.toml");
  auto r = testing::run_shutter("render " + scene +
                                " --resolution 160x90 --frames 40-47 --spp 1 -q -o " +
                                (dir / "wheel.mkv"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = testing::run_shutter("analyze wheel " + (dir / "wheel.mkv") + " --scene " + scene +
                           " --first-frame 40 --csv " + (dir / "wheel.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::istringstream csv(read_text(dir / "wheel.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "frame,true_speed,predicted_speed,apparent_speed,contrast,contrast_db,noise_db,"
            "readable");
  // At 160x90 and one sample per pixel, jagged edges move each step's phase by up to ~0.01
  // rad (0.04 rev/s); over the steps that averages out.
  int rows = 0;
  double error_sum = 0;
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string frame, truth, predicted, apparent;
    std::getline(fields, frame, ',');
    std::getline(fields, truth, ',');
    std::getline(fields, predicted, ',');
    std::getline(fields, apparent, ',');
    EXPECT_EQ(std::stoi(frame), 40 + rows);
    if (rows++ == 0) continue;  // no step into the first frame
    EXPECT_NEAR(std::stod(apparent), std::stod(predicted), 0.05) << line;
    error_sum += std::stod(apparent) - std::stod(predicted);
  }
  EXPECT_EQ(rows, 8);
  EXPECT_LT(std::abs(error_sum / 7), 0.01);
  r = testing::run_shutter("montage " + (dir / "wheel.mkv") + " " + (dir / "wheel.mkv") +
                           " --columns 1 --label one --label two --readout " + scene + " -o " +
                           (dir / "panels_%04d.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  // The captions land where they go and nowhere else: against the same montage without them,
  // pixels change in each panel's label band (top) and readout band (bottom), and none between.
  r = testing::run_shutter("montage " + (dir / "wheel.mkv") + " " + (dir / "wheel.mkv") +
                           " --columns 1 -o " + (dir / "plain_%04d.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  const Image captioned = read_image(dir / "panels_0007.png");
  const Image plain = read_image(dir / "plain_0007.png");
  ASSERT_EQ(captioned.width(), plain.width());
  ASSERT_EQ(captioned.height(), plain.height());
  const int gutter = 8;
  const int panel = (plain.height() - gutter) / 2;
  // The gutter between the panels is black in both.
  for (int y = panel; y < panel + gutter; ++y) {
    for (int x = 0; x < plain.width(); ++x) ASSERT_EQ(captioned.at(x, y), (Color{0, 0, 0})) << y;
  }
  auto changed = [&](int panel_index, int y0, int y1) {
    int count = 0;
    const int top = panel_index * (panel + gutter);
    for (int y = top + y0; y < top + y1; ++y) {
      for (int x = 0; x < plain.width(); ++x) count += !(captioned.at(x, y) == plain.at(x, y));
    }
    return count;
  };
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(changed(i, 0, panel / 3), 30) << "label of panel " << i;
    EXPECT_GT(changed(i, 2 * panel / 3, panel), 30) << "readout of panel " << i;
    EXPECT_EQ(changed(i, panel / 3 + 2, 2 * panel / 3 - 6), 0) << "between, panel " << i;
  }
  r = testing::run_shutter("montage " + (dir / "wheel.mkv") + " --label a --label b -o " +
                           (dir / "bad.mkv"));
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace shutter
