// Space-time sampling shaped to motion (issue 18): the strata the model asks for, every pattern
// unbiased under them, each pixel's motion from the scene, and the gain the model predicts.
#include "sampling/space_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>
#include <vector>

#include "analysis/image_metrics.h"
#include "core/hash.h"
#include "objects/fence.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"
#include "render/exact_area.h"
#include "render/exact_renderer.h"
#include "render/frame_renderer.h"
#include "render/pixel_motion_field.h"
#include "sampling/auto_pattern.h"
#include "sampling/model_verdicts.h"
#include "sampling/motion_shaped_pattern.h"
#include "sampling/moving_bar.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

std::tuple<std::size_t, std::size_t, std::size_t> grid(const Strata& s) {
  return {s.nx, s.ny, s.nt};
}

// The share of a 200 x 200 x 64 midpoint grid over (x, y, t) that sees the trial's bar: what
// its exact value is the limit of.
double midpoint_grid_value(const BarTrial& trial) {
  constexpr int side = 200, slabs = 64;
  std::vector<SamplePoint> row;
  std::size_t seen = 0;
  for (int i = 0; i < side; ++i) {
    row.clear();
    for (int j = 0; j < side; ++j) {
      for (int k = 0; k < slabs; ++k) {
        row.push_back({(i + 0.5) / side, (j + 0.5) / side, (k + 0.5) / slabs});
      }
    }
    seen += points_seeing(trial, row);
  }
  return static_cast<double>(seen) / (side * side * slabs);
}

// The area of the unit square where x·c + y·s ≤ level: that half-plane, as a quadrilateral
// reaching far past the square, clipped by it (render/exact_area.h). A route to a bar's cover
// that shares nothing with the model's.
double area_below(double c, double s, double level) {
  // The square lies within √2 of the origin: along the line, and back from it to past the
  // square's far side, as far as that is.
  constexpr double far = 10;
  const double depth = std::max(level, 0.0) + far;
  const Point2 on_line{level * c, level * s}, along{-s * far, c * far},
      back{-c * depth, -s * depth};
  const Point2 half_plane[] = {{on_line.x + along.x, on_line.y + along.y},
                               {on_line.x - along.x, on_line.y - along.y},
                               {on_line.x - along.x + back.x, on_line.y - along.y + back.y},
                               {on_line.x + along.x + back.x, on_line.y + along.y + back.y}};
  return convex_polygon_box_area(half_plane, {.x0 = 0, .y0 = 0, .x1 = 1, .y1 = 1});
}

// The trial's value from the clipped square: what its bars cover at each of 16384 midpoint
// instants, averaged. Within 1e-7 of the exact value for the bars below.
double clipped_value(const BarTrial& trial) {
  const MovingBar& bar = trial.bar;
  const double c = trial.cos_angle, s = trial.sin_angle;
  auto covered = [&](double near) {
    // The normal coordinate spans at most [-√2, √2]: the bars that can meet the square.
    const double p = bar.period;
    const double first = p > 0 ? std::floor((-2 - near - bar.width) / p) : 0;
    const double last = p > 0 ? std::ceil((2 - near) / p) : 0;
    double area = 0;
    for (double k = first; k <= last; ++k) {
      const double edge = near + k * p;
      area += area_below(c, s, edge + bar.width) - area_below(c, s, edge);
    }
    return area;
  };
  if (bar.speed == 0) return covered(trial.start);
  constexpr int instants = 16384;
  double sum = 0;
  for (int i = 0; i < instants; ++i) sum += covered(trial.start + bar.speed * (i + 0.5) / instants);
  return sum / instants;
}

// One pixel's points, moving as `motion` says, as the renderer asks for a packet's.
std::size_t moving_points(const Pattern& pattern, std::uint64_t key, const PixelMotion& motion,
                          std::span<SamplePoint> out) {
  std::size_t placed = 0;
  pattern.generate_moving_pixels({&key, 1}, motion, out, {&placed, 1});
  return placed;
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
      ASSERT_EQ(moving_points(*pattern, key, motion, points), 64u);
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
// its exact value within 3σ, at every speed, and for bars repeated along their motion (whose
// model cells choose differently).
TEST(SpaceTime, EveryPatternIsUnbiasedUnderMotionShaping) {
  constexpr int trials = 2000;
  for (const MovingBar& bar :
       {MovingBar{.speed = 0}, MovingBar{.speed = 0.7}, MovingBar{.speed = 4},
        MovingBar{.speed = 30}, MovingBar{.speed = 0.9, .width = 0.3, .period = 0.8},
        MovingBar{.speed = 3, .width = 0.5, .period = 1.3}}) {
    const double speed = bar.speed;
    std::vector<BarTrial> bars;
    for (int k = 0; k < trials; ++k) bars.push_back(draw_bar(bar, pixel_key(7, 3, k, 0)));
    for (const std::string& name : patterns().names()) {
      const auto pattern = make_pattern({.name = name, .space_time = SpaceTime::Motion});
      std::vector<SamplePoint> points(16);
      double sum = 0, squares = 0;
      for (int k = 0; k < trials; ++k) {
        const std::size_t placed =
            moving_points(*pattern, pixel_key(8, 3, k, 1), bar_motion(bars[k]), points);
        const auto seen = static_cast<double>(points_seeing(bars[k], {points.data(), placed}));
        const double error = seen / static_cast<double>(placed) - bars[k].exact;
        sum += error;
        squares += error * error;
      }
      const double mean = sum / trials, sigma = std::sqrt(squares / trials - mean * mean);
      EXPECT_LT(std::abs(mean), 3 * sigma / std::sqrt(trials) + 1e-12) << name << " at " << speed;
    }
  }
}

// A repeated bar's exact value is its integral over the unit cube, which a fine midpoint grid
// over (x, y, t) approaches; and its trials' angles keep to the band asked for, in every
// quadrant.
TEST(SpaceTime, RepeatedBarsIntegrateExactlyAtTheirAngles) {
  const MovingBar bars[] = {
      {.speed = 0, .width = 0.2, .period = 0.5},
      {.speed = 0.9, .width = 0.4, .period = 1.1},
      {.speed = 3, .width = 0.25, .period = 0.7, .angle_min = 0.4, .angle_max = 1.1}};
  for (const MovingBar& bar : bars) {
    std::set<int> quadrants;
    for (std::uint64_t key = 1; key <= 24; ++key) {
      const BarTrial trial = draw_bar(bar, key);
      const double angle = std::atan2(std::abs(trial.sin_angle), std::abs(trial.cos_angle));
      EXPECT_GE(angle, bar.angle_min - 1e-12);
      EXPECT_LE(angle, bar.angle_max + 1e-12);
      quadrants.insert(2 * (trial.cos_angle < 0) + (trial.sin_angle < 0));
      if (key > 3) continue;
      EXPECT_NEAR(trial.exact, midpoint_grid_value(trial), 2e-3) << bar.speed;
    }
    EXPECT_EQ(quadrants.size(), 4u) << bar.speed;
  }
}

// Each trial's exact value, in closed form, is what the square clipped by its bars gives: one
// bar and repeated ones, still, barely moving (where a difference quotient would lose every
// digit), slow and fast, narrow and wide, passing many periods in the shutter, at any angle
// and near an axis (where the normal coordinate's density is nearly a box).
TEST(SpaceTime, ExactValuesMatchTheSquareClippedByEachBar) {
  const MovingBar bars[] = {{.speed = 0, .width = 0.3},
                            {.speed = 1e-300, .width = 0.3},
                            {.speed = 1e-9, .width = 2},
                            {.speed = 1e-4, .width = 64},
                            {.speed = 1e-9, .width = 0.2, .period = 0.5},
                            {.speed = 0.7, .width = 2},
                            {.speed = 30, .width = 8},
                            {.speed = 64, .width = 0.05},
                            {.speed = 0, .width = 0.2, .period = 0.5},
                            {.speed = 0.9, .width = 0.4, .period = 1.1},
                            {.speed = 20, .width = 3, .period = 7},
                            {.speed = 8, .width = 0.02, .period = 0.05}};
  for (const MovingBar& kind : bars) {
    for (const double widest_angle : {std::numbers::pi / 2, std::numbers::pi / 128}) {
      MovingBar bar = kind;
      bar.angle_max = widest_angle;
      for (std::uint64_t key = 1; key <= 4; ++key) {
        const BarTrial trial = draw_bar(bar, key);
        EXPECT_NEAR(trial.exact, clipped_value(trial), 1e-7)
            << "speed " << bar.speed << " width " << bar.width << " period " << bar.period
            << " angle within " << widest_angle << " key " << key;
      }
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

// A bar with spreads gives each trial a bar of its own within them: its width and its ratio of
// period to width within half the size spread either side, its periods passing in the shutter
// within half the speed spread; each trial's exact value is its own bar's.
TEST(SpaceTime, SpreadBarsDrawEachTrialsOwnBarWithinThem) {
  const MovingBar bar{
      .speed = 1.1, .width = 0.3, .period = 0.8, .size_spread = 0.5, .speed_spread = 0.125};
  auto within = [](double value, double about, double spread) {
    const double octaves = std::log2(value / about);
    return octaves >= -0.5 * spread - 1e-12 && octaves <= 0.5 * spread + 1e-12;
  };
  double lowest_width = bar.width, highest_width = bar.width;
  for (const BarTrial& trial : draw_bars(bar, 256)) {
    EXPECT_TRUE(within(trial.bar.width, bar.width, bar.size_spread));
    EXPECT_TRUE(
        within(trial.bar.period / trial.bar.width, bar.period / bar.width, bar.size_spread));
    EXPECT_TRUE(
        within(trial.bar.speed / trial.bar.period, bar.speed / bar.period, bar.speed_spread));
    EXPECT_EQ(trial.bar.size_spread, 0);
    lowest_width = std::min(lowest_width, trial.bar.width);
    highest_width = std::max(highest_width, trial.bar.width);
  }
  EXPECT_LT(highest_width / lowest_width, std::exp2(bar.size_spread));
  EXPECT_GT(highest_width / lowest_width, std::exp2(0.9 * bar.size_spread));
  const BarTrial trial = draw_bar(bar, 5);
  EXPECT_NEAR(trial.exact, midpoint_grid_value(trial), 2e-3);
}

// The candidate the model, on all the trials of the cell `motion` falls in, finds the most
// accurate for n points (the first of equals): what ModelVerdicts decides, without its race
// (which can end sooner, once all but one are clearly behind).
std::size_t model_best(const std::vector<const Pattern*>& candidates, std::size_t n,
                       const PixelMotion& motion) {
  const MovingBar bar = ModelVerdicts::model_bar(motion);
  const auto trials = draw_bars(bar, ModelVerdicts::model_trials);
  std::size_t best = 0;
  double lowest = moving_bar_mse(*candidates[0], trials, n);
  for (std::size_t c = 1; c < candidates.size(); ++c) {
    const double mse = moving_bar_mse(*candidates[c], trials, n);
    if (mse < lowest) best = c, lowest = mse;
  }
  return best;
}

// A model cell keeps what decides a verdict within half its step: a bar much wider than the
// domain (a near spoke at 640x360) still matters by how long it covers a point, its width over
// its speed, so its width is not cut down to the domain's.
TEST(SpaceTime, ModelCellsKeepWhatMovesWithinHalfAStep) {
  for (const double width : {0.2, 3.0, 10.0, 40.0}) {
    for (const double speed : {0.5, 7.0, 60.0}) {
      const PixelMotion motion{.slowest = speed, .fastest = speed, .bar_width = width};
      const MovingBar bar = ModelVerdicts::model_bar(motion);
      EXPECT_NEAR(std::log2(bar.width / width), 0, 0.5 * bar.size_spread + 1e-9) << width;
      EXPECT_NEAR(std::log2(bar.speed / speed), 0, 0.5 * bar.speed_spread + 1e-9) << speed;
    }
  }
}

// A far fence's pickets, many to a domain, move a fraction of it in a shutter but pass nearly
// a whole period: their cell keeps them as thin, as close and as fast for their period as
// they are, not a still bar eight times wider.
TEST(SpaceTime, ModelCellsKeepFinePicketsPassingPeriods) {
  const PixelMotion far_pickets{.slowest = 0.042,
                                .fastest = 0.042,
                                .heading_x = 1,
                                .heading_y = 0,
                                .heading_known = true,
                                .bar_width = 0.0183,
                                .bar_period = 0.0457};
  const MovingBar bar = ModelVerdicts::model_bar(far_pickets);
  EXPECT_NEAR(std::log2(bar.width / 0.0183), 0, 0.5 * bar.size_spread + 1e-9);
  EXPECT_NEAR(std::log2(bar.period / 0.0457), 0, 0.5 * bar.size_spread + 1e-9);
  EXPECT_NEAR(std::log2((bar.speed / bar.period) / (0.042 / 0.0457)), 0,
              0.5 * bar.speed_spread + 1e-9);
}

// A motion along x, its content being bars of this width repeating this far apart.
PixelMotion along_x(double speed, double bar_width, double bar_period) {
  return {.slowest = speed,
          .fastest = speed,
          .heading_x = 1,
          .heading_y = 0,
          .heading_known = true,
          .bar_width = bar_width,
          .bar_period = bar_period};
}

// A pattern that does not shape its own strata takes joint or padded points as the moving-bar
// model finds for the cell of what moves: thin pickets repeating about as far as they move
// (the picket fence) want joint points, where one wide bar crossing many domains wants padded
// ones.
TEST(SpaceTime, JointOrPaddedFollowsTheModelForWhatMoves) {
  const auto pattern = make_pattern({.name = "best-candidate", .space_time = SpaceTime::Motion});
  const auto& shaped = dynamic_cast<const MotionShapedPattern&>(*pattern);
  const auto joint = make_pattern({.name = "best-candidate", .space_time = SpaceTime::Cube});
  const auto padded = make_pattern({.name = "best-candidate", .space_time = SpaceTime::Padded});
  using Shape = MotionShapedPattern::Shape;
  auto model_says = [&](const PixelMotion& motion) {
    return model_best({joint.get(), padded.get()}, 16, motion) == 0 ? Shape::Joint : Shape::Padded;
  };
  const PixelMotion pickets = along_x(2, 0.87, 2.17);
  PixelMotion one_bar = pickets;
  one_bar.slowest = one_bar.fastest = 16;
  one_bar.bar_width = 2;
  one_bar.bar_period = 0;
  EXPECT_EQ(shaped.shape_for(16, pickets), Shape::Joint);
  EXPECT_EQ(model_says(pickets), Shape::Joint);
  EXPECT_EQ(shaped.shape_for(16, one_bar), Shape::Padded);
  EXPECT_EQ(model_says(one_bar), Shape::Padded);
  for (const double speed : {0.3, 1.0, 5.0, 40.0}) {
    for (const double width : {0.1, 0.6, 3.0}) {
      PixelMotion m = pickets;
      m.slowest = m.fastest = speed;
      m.bar_width = width;
      m.bar_period = 2.5 * width;
      EXPECT_EQ(shaped.shape_for(16, m), model_says(m)) << speed << " " << width;
    }
  }
}

// auto is Sobol' wherever nothing moves; a moving pixel takes Sobol's, Hammersley's or
// Halton's points, joint or padded, as the model finds for what moves there: Hammersley's for
// thin pickets moving a tenth of a domain along x, where its i/n lattice runs, but not for a
// wide bar moving fast across the diagonal.
TEST(SpaceTime, AutoTakesHammersleyWhereTheModelFindsItBetter) {
  const auto pattern = make_pattern({.name = "auto", .space_time = SpaceTime::Motion});
  const auto& automatic = dynamic_cast<const AutoPattern&>(*pattern);
  const auto sobol = make_pattern({.name = "sobol", .space_time = SpaceTime::Cube});
  std::vector<const Pattern*> listed;
  for (const auto& c : automatic.candidates()) listed.push_back(c.get());
  ASSERT_EQ(listed.size(), 6u);
  EXPECT_EQ(listed[0]->name(), "sobol");
  std::vector<SamplePoint> a(64), b(64);
  for (std::uint64_t key : {1u, 2u}) {
    ASSERT_EQ(pattern->generate(key, a), 64u);
    ASSERT_EQ(sobol->generate(key, b), 64u);
    EXPECT_EQ(a, b);
    ASSERT_EQ(moving_points(*pattern, key, {}, a), 64u);
    EXPECT_EQ(a, b);
  }
  const PixelMotion pickets = along_x(0.1, 0.044, 0.11);
  const PixelMotion diagonal_bar{.slowest = 16,
                                 .fastest = 16,
                                 .heading_x = 0.7071,
                                 .heading_y = 0.7071,
                                 .heading_known = true};
  for (const PixelMotion& motion : {pickets, diagonal_bar}) {
    EXPECT_EQ(automatic.chosen(64, motion).name(), listed[model_best(listed, 64, motion)]->name());
  }
  EXPECT_TRUE(automatic.chosen(64, pickets).name().starts_with("hammersley"));
  EXPECT_TRUE(automatic.chosen(64, diagonal_bar).name().starts_with("sobol"));
  EXPECT_EQ(automatic.chosen(64, {}).name(), "sobol");
}

// A model cell tells a lattice from a net where the pixel's own tilt does. At a thousand
// points Hammersley's i/n lattice loses much of its lead over Sobol' to a tilt of a few
// degrees, so a cell whose trials tilt much more than the pixel's content would call them
// equal where the pixel, and the rendered frame, find Hammersley clearly better. The motions
// are the picket fence's at 320x180 (frame 20, row 96), each within a degree of x.
TEST(SpaceTime, ModelCellsJudgeANearAxisHeadingAsItTilts) {
  const auto hammersley = make_pattern({.name = "hammersley", .space_time = SpaceTime::Cube});
  const auto sobol = make_pattern({.name = "sobol", .space_time = SpaceTime::Cube});
  constexpr std::size_t n = 1024;
  struct Pickets {
    double speed, tilt, width, period;
  };
  for (const Pickets p :
       {Pickets{0.615, 0.0106, 0.269, 0.673}, Pickets{1.034, 0.0033, 0.451, 1.128},
        Pickets{1.560, 0.0040, 0.679, 1.698}}) {
    PixelMotion motion = along_x(p.speed, p.width, p.period);
    motion.heading_x = std::cos(p.tilt);
    motion.heading_y = std::sin(p.tilt);
    MovingBar own{.speed = p.speed, .width = p.width, .period = p.period};
    own.angle_min = own.angle_max = p.tilt;
    auto sobol_over_hammersley = [&](const MovingBar& bar) {
      const auto trials = draw_bars(bar, 2000);
      return moving_bar_mse(*sobol, trials, n) / moving_bar_mse(*hammersley, trials, n);
    };
    EXPECT_GT(sobol_over_hammersley(own), 1.5) << p.speed;
    EXPECT_GT(sobol_over_hammersley(ModelVerdicts::model_bar(motion)), 1.1) << p.speed;
  }
}

// The fence tells each pixel what moves through it: its pickets, as wide and as far apart as
// the camera shows them there, moving along it.
TEST(SpaceTime, PixelMotionKnowsTheFencesPickets) {
  const Scene scene = load_scene(testing::source_path("scenes/picket_fence.toml"));
  const Fence& fence = scene.object<Fence>(0);
  const Camera film(scene.camera, 640, 360);
  const Shutter shutter = Shutter::from_angle(360);
  const PixelMotionField field(scene, film, shutter.interval_of(20, scene.frame_duration()), 0.5);
  int on_fence = 0;
  for (int px = 0; px < 640; px += 32) {
    const PixelMotion m = field.at(px, 200, 1);
    if (m.still()) continue;
    ++on_fence;
    EXPECT_TRUE(m.heading_known);
    // The pickets' sides stand near upright on the film, and only motion across them counts:
    // the heading stays near x however far the fence's own motion tilts in perspective.
    EXPECT_LT(m.heading_y, std::sin(std::numbers::pi / 32)) << px;
    EXPECT_NEAR(m.bar_width / m.bar_period, fence.picket_width / fence.spacing, 1e-9);
    // One frame slides the fence by 0.92 of its spacing (the scene's own comment).
    EXPECT_NEAR(m.fastest / m.bar_period, 0.92, 0.1) << px;
  }
  EXPECT_GE(on_fence, 5);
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
  // Its spokes, one every 1/spokes of the circle at the pixel's radius, as wide as they are.
  // (The wheel measures its film scale over a short step, hence the tolerance.)
  EXPECT_NEAR(spokes.bar_width, w.spoke_width * pixels_per_unit, 1e-4 * spokes.bar_width);
  const double spacing = 2 * std::numbers::pi * (rho + 0.5 / pixels_per_unit) / w.spokes;
  EXPECT_NEAR(spokes.bar_period, spacing * pixels_per_unit, 1e-4 * spokes.bar_period);
  const PixelMotion rim_edge =
      field.at(320 + static_cast<int>(w.rim_inner_radius() * pixels_per_unit), 180, 1);
  EXPECT_TRUE(rim_edge.mixed());
  EXPECT_TRUE(field.at(5, 5, 4).still());
}

// Under an orthographic camera, still or moving, the wheel is in a block's motion exactly where
// its disc comes within the block's reach on the film at the shutter's opening: just inside
// that, in every direction, it is there, and just outside it is not.
TEST(SpaceTime, TheWheelsMotionEndsAtItsRimGrownByTheReach) {
  const Scene scene = testing::wheel_scene(2.5, 640, 360);
  const Wheel& w = scene.object<Wheel>(0);
  for (const Vec3 velocity : {Vec3{0, 0, 0}, Vec3{0.3, -0.2, 0}}) {
    CameraDesc desc = scene.camera;
    desc.velocity = velocity;
    const Camera film(desc, 640, 360);
    const double open = 0.4, close = open + 1.0 / 24, reach = 2.5;
    const Point2 centre = film.project({w.center_x, w.center_y, 0}, open);
    const double edge = w.radius * film.pixels_per_unit() + reach;
    for (int k = 0; k < 16; ++k) {
      const double angle = 2 * std::numbers::pi * (k + 0.3) / 16;
      auto at = [&](double distance) {
        return Point2{centre.x + distance * std::cos(angle), centre.y + distance * std::sin(angle)};
      };
      EXPECT_TRUE(w.film_motion(film, at(edge - 1e-3), reach, open, close, scene.duration()))
          << "direction " << k;
      EXPECT_FALSE(w.film_motion(film, at(edge + 1e-3), reach, open, close, scene.duration()))
          << "direction " << k;
    }
  }
}

// `--spp N` alone samples the way the bench finds best: auto, shaped to motion.
TEST(SpaceTime, TheCommandsDefaultToAutoShapedToMotion) {
  const testing::TempDir dir;
  const auto r = testing::run_shutter("render " + testing::source_path("scenes/wagon_wheel.toml") +
                                      " --frames 0 --spp 4 " + "--resolution 32x18 -q -o " +
                                      (dir / "f_%d.exr") + " --stats " + (dir / "s.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string stats = testing::read_file(dir / "s.json");
  EXPECT_NE(stats.find("\"pattern\": \"auto\""), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"space_time\": \"motion\""), std::string::npos) << stats;
}

}  // namespace
}  // namespace shutter
