// Where each method is known to fail: the failure is seen by a metric, and the method
// recommended there stays stable across frames and seeds (issue 7). Fixed seeds throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/convergence.h"
#include "analysis/image_metrics.h"
#include "objects/fence.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"
#include "render/corner_refiner.h"
#include "render/exact_renderer.h"
#include "render/frame_renderer.h"
#include "render/progressive_refiner.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

Image render_pattern(const SceneGeometry& geometry, const PatternSpec& spec, int spp, int width,
                     int height, double angle, std::int64_t frame, std::uint64_t seed = 1,
                     FrameStats* stats = nullptr) {
  const auto pattern = make_pattern(spec);
  const BoxFilter box;
  return FrameRenderer(geometry, *pattern, box,
                       {.width = width,
                        .height = height,
                        .samples_per_pixel = spp,
                        .seed = seed,
                        .shutter = Shutter::from_angle(angle)})
      .render(frame, stats);
}

// The checkerboard's far field, the rows just below the horizon where checks are smaller than
// a pixel: the RMS of the error after averaging it over 4x4-pixel blocks. Averaging keeps the
// low spatial frequencies, where moiré lives, and takes noise down by a factor of 4.
double far_field_low_pass_error(const Image& a, const Image& reference) {
  constexpr int block = 4, rows = 16;
  int horizon = 0;  // the first row, down the middle column, that is not sky
  while (horizon < reference.height() &&
         std::abs(reference.at(reference.width() / 2, horizon).g - 0.7f) < 0.05f) {
    ++horizon;
  }
  double squares = 0;
  int blocks = 0;
  for (int by = horizon; by + block <= std::min(horizon + rows, a.height()); by += block) {
    for (int bx = 0; bx + block <= a.width(); bx += block) {
      double sum = 0;
      for (int y = by; y < by + block; ++y) {
        for (int x = bx; x < bx + block; ++x) sum += a.at(x, y).g - reference.at(x, y).g;
      }
      const double mean = sum / (block * block);
      squares += mean * mean;
      ++blocks;
    }
  }
  return std::sqrt(squares / blocks);
}

struct Loaded {
  Scene scene;
  EmbreeDevice device;
  SceneGeometry geometry;
  explicit Loaded(const std::string& name)
      : scene(load_scene(testing::source_path("scenes/" + name + ".toml"))),
        geometry(device, scene) {}
};

// The checkerboard's reference: 1024 jittered samples per pixel (its own noise, after the
// low-pass, is about 0.003), seed of its own.
Image board_reference(const SceneGeometry& board) {
  return render_pattern(board, {.name = "jittered"}, 1024, 256, 144, 0, 0, 99);
}

// Regular sampling's moiré: on the checkerboard's still far field, a 2D lattice of 2x2, 4x4 and
// 8x8 positions per pixel errs well beyond jittered sampling with as many positions, at every
// count and seed. Its structured error falls as the lattice gets finer, as jittered's noise
// does, so regular sampling needs about four times the samples for jittered's error. (In 3D
// at a 0° shutter a 16-sample lattice is 2x2 positions at 4 instants, no finer than 4
// samples, which is why the counts here are 2D.) Figures in docs/testing.md.
TEST(Stability, RegularSamplingShowsMoireOnTheCheckerboardAtEveryCount) {
  Loaded board("checkerboard");
  const Image reference = board_reference(board.geometry);
  auto error = [&](const char* name, int spp, std::uint64_t seed) {
    return far_field_low_pass_error(
        render_pattern(board.geometry, {.name = name, .dims = 2}, spp, 256, 144, 0, 0, seed),
        reference);
  };
  double previous_regular = 1;
  for (int spp : {4, 16, 64}) {
    const double regular = error("regular", spp, 1);
    EXPECT_LT(regular, 0.75 * previous_regular) << spp << " spp: a finer lattice";
    previous_regular = regular;
    for (std::uint64_t seed : {1, 2, 3}) {
      EXPECT_GT(regular, 1.4 * error("jittered", spp, seed)) << spp << " spp, seed " << seed;
    }
  }
  EXPECT_GT(error("regular", 16, 1), 0.8 * error("jittered", 4, 1));
}

// Regular space-time sampling strobes a turning wheel: its error against exact stays well
// above jittered sampling's as the lattice gets finer (measured 1.8x to 2.1x from 27 to 125
// spp), for every frame and seed tried.
TEST(Stability, RegularTimeSamplingInterferesOnTheWheelAndJitteredStaysQuiet) {
  Loaded wheel("wagon_wheel");
  constexpr int w = 96, h = 54;
  const BoxFilter box;
  const ExactRenderer exact(wheel.scene, w, h, Shutter::from_angle(360), box);
  for (std::int64_t frame : {40, 60}) {
    const Image reference = exact.render(frame);
    for (int spp : {27, 64}) {
      const double regular =
          frame_error(render_pattern(wheel.geometry, {.name = "regular"}, spp, w, h, 360, frame),
                      reference)
              .rmse;
      for (std::uint64_t seed : {1, 2}) {
        const double jittered = frame_error(render_pattern(wheel.geometry, {.name = "jittered"},
                                                           spp, w, h, 360, frame, seed),
                                            reference)
                                    .rmse;
        EXPECT_GT(regular, 1.6 * jittered)
            << "frame " << frame << ", " << spp << " spp, seed " << seed;
      }
    }
  }
}

// The variance of a pixel's value over seeds, averaged over the pixels.
double variance_over_seeds(const SceneGeometry& geometry, const PatternSpec& spec, int spp,
                           double angle) {
  constexpr int w = 64, h = 36, seeds = 8;
  std::vector<Image> renders;
  for (int s = 0; s < seeds; ++s)
    renders.push_back(render_pattern(geometry, spec, spp, w, h, angle, 40, s));
  double total = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double sum = 0, squares = 0;
      for (const Image& r : renders) {
        sum += r.at(x, y).g;
        squares += r.at(x, y).g * r.at(x, y).g;
      }
      total += std::max(0.0, (squares - sum * sum / seeds) / (seeds - 1));
    }
  }
  return total / (w * h);
}

// Over 8 seeds: a still wheel's edges at 64 spp, and the blurred wheel at 16 and 64 spp, where
// stratification in time helps less.
TEST(Stability, RandomSamplingVariesFarMoreAcrossSeedsThanJittered) {
  Loaded wheel("wagon_wheel");
  auto ratio = [&](int spp, double angle) {
    return variance_over_seeds(wheel.geometry, {.name = "random"}, spp, angle) /
           variance_over_seeds(wheel.geometry, {.name = "jittered"}, spp, angle);
  };
  EXPECT_GT(ratio(64, 0), 3.0);
  EXPECT_GT(ratio(16, 360), 1.4);
  EXPECT_GT(ratio(64, 360), 1.8);
}

// Semi-jittered sampling with a small jitter is nearly the lattice: its moiré stays (measured
// 0.066 at 16 spp against jittered's 0.023).
TEST(Stability, SemiJitterLeavesAStructuredError) {
  Loaded board("checkerboard");
  const Image reference = board_reference(board.geometry);
  const PatternSpec semi{.name = "semi-jittered", .jitter_extent = 0.1};
  for (std::uint64_t seed : {1, 2}) {
    const double structured = far_field_low_pass_error(
        render_pattern(board.geometry, semi, 16, 256, 144, 0, 0, seed), reference);
    const double jittered = far_field_low_pass_error(
        render_pattern(board.geometry, {.name = "jittered"}, 16, 256, 144, 0, 0, seed), reference);
    EXPECT_GT(structured, 2.5 * jittered) << "seed " << seed;
  }
}

TEST(Stability, PaddedTimeConvergesMoreSlowlyThanJointSpaceTimeOnAMovingEdge) {
  for (const char* name : {"jittered", "sobol", "halton"}) {
    const auto joint = make_pattern({.name = name, .dims = 3});
    const auto padded = make_pattern({.name = name, .dims = 3, .space_time = SpaceTime::Padded});
    const double joint_slope =
        convergence_curve(*joint, TestIntegrand::MovingDisk, 16, 1024, 128).slope;
    const double padded_slope =
        convergence_curve(*padded, TestIntegrand::MovingDisk, 16, 1024, 128).slope;
    EXPECT_GT(padded_slope, joint_slope + 0.15) << name;  // MSE slopes: less steep is slower
  }
}

TEST(Stability, PoissonDiskAtAnImpossibleDensityReportsItsShortfallAndStillRenders) {
  Loaded wheel("wagon_wheel");
  FrameStats stats;
  const Image image =
      render_pattern(wheel.geometry, {.name = "poisson-disk", .poisson_radius = 1.0}, 256, 32, 18,
                     360, 40, 1, &stats);
  EXPECT_EQ(stats.short_pixels, 32u * 18u);  // every pixel placed fewer than it was asked for
  for (int y = 0; y < 18; ++y) {
    for (int x = 0; x < 32; ++x) EXPECT_TRUE(std::isfinite(image.at(x, y).r));
  }
}

// Pickets 0.2 pixel wide drift by 0.37 pixel a frame. The corner refiner's lattice catches a
// picket only in the frames it happens to cover a sample column, so pickets blink: flicker
// against the exact sequence. A minimum level of 2 puts sample columns 1/8 pixel apart, and
// the blinking stops.
TEST(Stability, MissedThinPicketsFlickerAndAMinimumLevelStopsIt) {
  Scene scene;
  scene.camera.width = 96;
  scene.camera.height = 8;
  scene.camera.projection =
      OrthographicProjection{.center_x = 0.48, .center_y = 0.04, .height = 0.08};
  scene.background = {0.1f, 0.1f, 0.1f};
  scene.animation = {.fps = 24, .frames = 12};
  Fence fence;
  fence.pickets = 25;
  fence.picket_width = 0.002;
  fence.spacing = 0.0337;
  fence.height = 10;
  fence.origin = {0.013, -5, 0};
  fence.velocity = 0.0037 * 24;
  fence.color = {1, 1, 1};
  scene.add(fence);
  EmbreeDevice device;
  const SceneGeometry geometry(device, scene);
  const BoxFilter box;
  const RenderSettings settings{.width = 96, .height = 8, .shutter = Shutter::from_angle(0)};
  const ExactRenderer exact(scene, 96, 8, settings.shutter, box);
  auto flicker = [&](const AdaptiveSettings& a) {
    const CornerRefiner refiner(geometry, settings, a);
    SequenceError e;
    for (int f = 0; f < 12; ++f) e.add(refiner.render(f), exact.render(f));
    return e.flicker();
  };
  const double lattice = flicker({.max_level = 3});
  const double minimum_level = flicker({.max_level = 3, .min_level = 2});
  EXPECT_GT(lattice, 0.02);
  EXPECT_GT(lattice, 4 * minimum_level);
}

// At 1 to 4 samples per pixel every method, joint or padded, and both adaptive refiners give
// finite pixels within the scene's colours: nothing negative, nothing over its brightest.
// At 1 to 4 samples per pixel no method gives a pixel that is not finite or lies outside what
// its filter can make of the scene's colours [lo, hi]: a box filter's pixels are means, inside
// [lo, hi]; Mitchell's negative lobes ring, and the guarded estimate keeps the ringing within
// (hi - lo) · 2s / (1 - 2s) for the filter's negative share s, where the bare Σ f·h / Σ h gave
// pixels in the hundreds.
TEST(Stability, NoMethodGivesNaNOrPixelsBeyondWhatItsFilterCanMakeAtLowSampleCounts) {
  Loaded wheel("wagon_wheel");
  const Scene& s = wheel.scene;
  float low = s.background.g, high = s.background.g;
  const Wheel& w = s.object<Wheel>(0);
  for (const Color& c : {w.rim_color, w.spoke_color, w.hub_color, s.background}) {
    low = std::min({low, c.r, c.g, c.b});
    high = std::max({high, c.r, c.g, c.b});
  }
  for (const std::string filter_name : {"box", "mitchell"}) {
    const auto filter = make_filter(filter_name);
    const double share = filter->negative_share();
    const double margin = (high - low) * 2 * share / (1 - 2 * share) + 1e-6;
    auto check = [&](const Image& image, const std::string& what) {
      for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
          for (float v : {image.at(x, y).r, image.at(x, y).g, image.at(x, y).b}) {
            ASSERT_TRUE(std::isfinite(v) && v >= low - margin && v <= high + margin)
                << filter_name << ", " << what << ": pixel " << x << "," << y << " = " << v;
          }
        }
      }
    };
    const RenderSettings low_spp{.width = 48, .height = 27, .shutter = Shutter::from_angle(360)};
    for (const auto& name : patterns().names()) {
      for (bool padded : {false, true}) {
        const auto pattern = make_pattern(
            {.name = name, .space_time = padded ? SpaceTime::Padded : SpaceTime::Cube});
        for (int spp = 1; spp <= 4; ++spp) {
          RenderSettings settings = low_spp;
          settings.samples_per_pixel = spp;
          check(FrameRenderer(wheel.geometry, *pattern, *filter, settings).render(50),
                name + (padded ? " padded " : " ") + std::to_string(spp) + " spp");
        }
      }
    }
    if (filter_name == "box") {
      check(CornerRefiner(wheel.geometry, low_spp, {.max_level = 2}).render(50), "corners");
    }
    const auto sobol = make_pattern({.name = "sobol"});
    for (int initial = 1; initial <= 4; ++initial) {
      check(ProgressiveRefiner(wheel.geometry, *sobol, *filter, low_spp,
                               {.initial_spp = initial, .max_spp = 4})
                .render(50),
            "progressive from " + std::to_string(initial));
    }
  }
}

}  // namespace
}  // namespace shutter
