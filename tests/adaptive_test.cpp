#include <gtest/gtest.h>

#include <set>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "objects/fence.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"
#include "objects/checkerboard.h"
#include "analysis/image_metrics.h"
#include "core/error.h"
#include "render/corner_quadrature.h"
#include "render/corner_refiner.h"
#include "render/exact_renderer.h"
#include "render/frame_renderer.h"
#include "render/progressive_refiner.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

// An orthographic view of the plane z = 0 in which one pixel is `pixel` world units, the
// image's left edge at x = 0 and its top at y = height * pixel.
Scene flat_scene(int width, int height, double pixel) {
  Scene scene;
  scene.source = "adaptive-test";
  scene.camera.width = width;
  scene.camera.height = height;
  scene.camera.projection = OrthographicProjection{
      .center_x = 0.5 * width * pixel, .center_y = 0.5 * height * pixel, .height = height * pixel};
  scene.background = {0.1f, 0.1f, 0.1f};
  return scene;
}

// A fence of static pickets standing across the whole image height.
Fence pickets(int count, double width, double spacing, double first_left, Color color) {
  Fence f;
  f.pickets = count;
  f.picket_width = width;
  f.spacing = spacing;
  f.height = 1e3;
  f.origin = {first_left, -1, 0};
  f.color = color;
  return f;
}

struct AdaptiveRender {
  Image image;
  FrameStats stats;
};

AdaptiveRender render_corners(const Scene& scene, AdaptiveSettings adaptive, double angle = 0) {
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  adaptive.record_map = true;
  const CornerRefiner refiner(geometry,
                              {.width = scene.camera.width, .height = scene.camera.height,
                               .seed = 3, .shutter = Shutter::from_angle(angle)},
                              adaptive);
  AdaptiveRender r;
  r.image = refiner.render(0, &r.stats);
  return r;
}

Image exact_frame(const Scene& scene, double angle = 0, std::int64_t frame = 0) {
  const BoxFilter box;
  return ExactRenderer(scene, scene.camera.width, scene.camera.height, Shutter::from_angle(angle),
                       box, 1e-7)
      .render(frame);
}

std::uint64_t lattice_positions(int width, int height, int level) {
  const std::uint64_t side = std::uint64_t{1} << level;
  return (width * side + 1) * (height * side + 1) + width * height * side * side;
}

TEST(CornerQuadrature, BothRulesAreExactForALinearImage) {
  // f(x, y) = 0.3 + 0.2x - 0.1y per channel (scaled), sampled at a unit square's corners.
  auto f = [](double x, double y, float scale) {
    return static_cast<float>(scale * (0.3 + 0.2 * x - 0.1 * y));
  };
  auto at = [&](double x, double y) { return Color{f(x, y, 1), f(x, y, 2), f(x, y, 0.5f)}; };
  const Color a = at(0, 0), b = at(1, 0), c = at(0, 1), d = at(1, 1), e = at(0.5, 0.5);
  for (const Color& v : {square_value(a, b, c, d, e), split_square_value(a, b, c, d, e),
                         split_square_value(b, a, d, c, e)}) {
    EXPECT_NEAR(v.r, f(0.5, 0.5, 1), 1e-6);
    EXPECT_NEAR(v.g, f(0.5, 0.5, 2), 1e-6);
    EXPECT_NEAR(v.b, f(0.5, 0.5, 0.5f), 1e-6);
  }
}

TEST(CornerRefiner, AConstantImageTakesOnlyTheInitialSamplesAndIsExact) {
  const Scene scene = flat_scene(16, 16, 0.01);
  const AdaptiveRender r = render_corners(scene, {.max_level = 3});
  EXPECT_EQ(r.stats.samples, lattice_positions(16, 16, 0));  // corners and centres, once each
  EXPECT_EQ(r.stats.possible_samples, lattice_positions(16, 16, 3));
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      EXPECT_EQ(r.image.at(x, y), scene.background);
      EXPECT_EQ(r.stats.refinement_map.at(x, y).r, 0.0f);
    }
  }
}

TEST(CornerRefiner, EachLatticePositionIsTracedOncePerTile) {
  // Everything refined from the start (min level = max level): a 16x16 image is one tile, so
  // a corner shared by 4 squares, or by 4 pixels, is traced once.
  Scene scene = flat_scene(16, 16, 0.01);
  scene.add(pickets(3, 0.033, 0.05, 0.011, {0.9f, 0.5f, 0.2f}));
  for (int level = 0; level <= 3; ++level) {
    const auto r = render_corners(scene, {.max_level = level, .min_level = level});
    EXPECT_EQ(r.stats.samples, lattice_positions(16, 16, level)) << "level " << level;
    EXPECT_EQ(r.stats.samples, r.stats.possible_samples);
  }
  // Tiles of 16x16 that the image's edges cut short, each with a cache of its own: the count
  // is every tile's distinct corners and centres, enumerated here square by square.
  Scene cut = flat_scene(37, 21, 0.01);
  cut.add(pickets(3, 0.033, 0.05, 0.011, {0.9f, 0.5f, 0.2f}));
  const int level = 2, units = 2 << level;
  std::uint64_t enumerated = 0;
  for (int ty = 0; ty < 21; ty += 16) {
    for (int tx = 0; tx < 37; tx += 16) {
      std::set<std::pair<int, int>> positions;
      for (int py = ty; py < std::min(ty + 16, 21); ++py) {
        for (int px = tx; px < std::min(tx + 16, 37); ++px) {
          for (int y = 0; y < units; y += 2) {
            for (int x = 0; x < units; x += 2) {
              const int X = px * units + x, Y = py * units + y;
              for (auto [dx, dy] : {std::pair{0, 0}, {2, 0}, {0, 2}, {2, 2}, {1, 1}}) {
                positions.emplace(X + dx, Y + dy);
              }
            }
          }
        }
      }
      enumerated += positions.size();
    }
  }
  const auto all = render_corners(cut, {.max_level = level, .min_level = level});
  EXPECT_EQ(all.stats.possible_samples, enumerated);
  EXPECT_EQ(all.stats.samples, enumerated);
  // One pixel, as the lecture draws it: never more than its 41 positions at level 2.
  Scene one = flat_scene(1, 1, 0.01);
  one.add(pickets(1, 0.003, 1, 0.004, {0.9f, 0.9f, 0.9f}));
  const auto r = render_corners(one, {.max_level = 2});
  EXPECT_EQ(r.stats.possible_samples, 41u);
  EXPECT_GT(r.stats.samples, 5u);
  EXPECT_LE(r.stats.samples, 41u);
}

TEST(CornerRefiner, AStaticEdgeRefinesOnlyThePixelsItCrossesAndLowersTheirError) {
  // A still wheel, white on black: in the exact image a pixel is crossed by an edge exactly
  // when it is neither 0 nor 1. (Hub, spokes and rim are all white: with the colour
  // criterion alone the edges between them are not edges.)
  const Scene scene = testing::wheel_scene(0.0, 63, 47);
  const Image exact = exact_frame(scene);
  const RefinementCriteria colour{.object = false, .signature = false};
  const auto initial = render_corners(scene, {.criteria = colour, .max_level = 0});
  const auto refined = render_corners(scene, {.criteria = colour, .max_level = 3});
  double initial_error = 0, refined_error = 0;
  int crossed = 0, refined_fully = 0;
  for (int y = 0; y < 47; ++y) {
    for (int x = 0; x < 63; ++x) {
      const float e = exact.at(x, y).r;
      const float depth = refined.stats.refinement_map.at(x, y).r;
      if (e < 1e-6f) {
        EXPECT_EQ(depth, 0.0f) << "pixel " << x << "," << y << " is not crossed";
        EXPECT_EQ(refined.image.at(x, y).r, 0.0f);
        continue;
      }
      // Inside, Embree's tessellated hub and rim leave slivers of background between parts
      // that the exact circles do not have; a sample may rightly find one.
      if (e > 1 - 1e-6f) continue;
      ++crossed;
      refined_fully += depth == 1.0f;
      initial_error += std::abs(initial.image.at(x, y).r - e);
      refined_error += std::abs(refined.image.at(x, y).r - e);
    }
  }
  ASSERT_GT(crossed, 100);
  // A pixel the edge only grazes can keep all five initial samples on one side: the miss
  // this refiner is known for.
  EXPECT_GT(refined_fully, 0.9 * crossed);
  EXPECT_LT(refined_error, 0.25 * initial_error);
}

// Every criterion off: only the initial phase (in a many-tile image, counting each tile's
// border corners once per tile).
constexpr RefinementCriteria none{.contrast = false, .object = false, .signature = false};

TEST(CornerRefiner, ObjectIdSeesAnEdgeColourCannotAndEachCriterionSwitchesOff) {
  Scene scene = flat_scene(32, 8, 0.01);
  scene.add(pickets(1, 0.1, 1, 0.1037, scene.background));  // invisible picket
  const std::uint64_t initial = render_corners(scene, {.criteria = none}).stats.samples;
  RefinementCriteria object_only{.contrast = false, .object = true, .signature = false};
  RefinementCriteria colour_only{.contrast = true, .object = false, .signature = false};
  EXPECT_GT(render_corners(scene, {.criteria = object_only}).stats.samples, initial);
  EXPECT_EQ(render_corners(scene, {.criteria = colour_only}).stats.samples, initial);
  colour_only.variance = true;
  EXPECT_EQ(render_corners(scene, {.criteria = colour_only}).stats.samples, initial);
}

TEST(CornerRefiner, TextureSignatureSeesCheckerCellsOfEqualColour) {
  Scene scene;
  scene.camera.width = 32;
  scene.camera.height = 16;
  scene.camera.projection =
      PinholeProjection{.position = {0.3, 4, 0.2}, .look_at = {0.3, 0, 0.2}, .up = {0, 0, -1},
                        .fov_degrees = 40};
  Checkerboard board;
  board.check_size = 0.37;
  board.colors = {Color{0.5f, 0.5f, 0.5f}, Color{0.5f, 0.5f, 0.5f}};
  scene.add(board);
  const std::uint64_t initial = render_corners(scene, {.criteria = none}).stats.samples;
  const RefinementCriteria signature{.contrast = false, .object = false, .signature = true};
  const RefinementCriteria others{.contrast = true, .variance = true, .object = true,
                                  .signature = false};
  const auto r = render_corners(scene, {.criteria = signature});
  EXPECT_GT(r.stats.samples, initial);
  EXPECT_EQ(render_corners(scene, {.criteria = others}).stats.samples, initial);
  const RefinementCriteria trace{.contrast = false, .object = false, .signature = false,
                                 .trace_hash = true};
  EXPECT_EQ(render_corners(scene, {.criteria = trace}).stats.samples, r.stats.samples);
}

// Pickets 0.2 pixel wide, 3.37 pixels apart, static. Corner and centre samples stand in
// columns half a pixel apart, so a picket narrower than that is hit only if it covers one of
// those columns: probability 2 x 0.2 = 0.4. Missed in the initial phase, it is never refined
// and never seen. Jittered initial samples give every sample row its own chance; a minimum
// level of 2 (columns 1/8 pixel apart) cannot miss it.
TEST(CornerRefiner, MissesThinPicketsAsTheGeometryPredictsAndJitterOrAMinimumLevelCatchThem) {
  constexpr int count = 90;
  constexpr double spacing = 3.37, width = 0.2;
  Scene scene = flat_scene(320, 24, 0.01);
  scene.add(pickets(count, width * 0.01, spacing * 0.01, 0.013, {1, 1, 1}));
  auto missed = [&](const AdaptiveSettings& a) {
    const Image image = render_corners(scene, a).image;
    int misses = 0;
    for (int i = 0; i < count; ++i) {
      const int column = static_cast<int>(std::floor(1.3 + i * spacing));
      bool seen = false;
      for (int y = 0; y < 24; ++y) seen |= image.at(column, y).r > scene.background.r + 1e-4f;
      misses += !seen;
    }
    return static_cast<double>(misses) / count;
  };
  const double expected = 1 - 2 * width;
  // 3 standard deviations of a binomial fraction over 90 pickets.
  EXPECT_NEAR(missed({.max_level = 3}), expected, 3 * std::sqrt(expected * (1 - expected) / count));
  EXPECT_LE(missed({.max_level = 3, .jitter_initial = true}), 1.0 / count);
  EXPECT_EQ(missed({.max_level = 3, .min_level = 2}), 0.0);
}

// The corner refiner under motion blur (docs/adaptive.md, In space-time): each lattice point
// averages instants stratified over the shutter, more of them where its square's instants
// disagree. With one instant a point it converges to a biased value, deeper levels bringing
// no gain (the squares stop where five instants agree by chance); as the budget grows in
// both, a level deeper and twice the instants a point, the error keeps falling, by a quarter
// or more a step, with no floor in sight at level 4 and 32 instants. (At one level alone the
// error flattens where the squares' spatial rule, not time, limits it.)
TEST(CornerRefiner, UnderMotionBlurItsErrorFallsWithTheBudgetAndNotWithLevelsAlone) {
  const Scene scene = testing::wheel_scene(2.0, 96, 54);
  const Image exact = exact_frame(scene, 360, 1);
  auto error = [&](int max_level, int max_instants) {
    EmbreeDevice device;
    SceneGeometry geometry(device, scene);
    const CornerRefiner refiner(
        geometry, {.width = 96, .height = 54, .seed = 3, .shutter = Shutter::from_angle(360)},
        {.max_level = max_level, .max_instants = max_instants});
    return frame_error(refiner.render(1), exact).rmse;
  };
  const double one_instant = error(2, 1);
  EXPECT_GT(error(4, 1), 0.8 * one_instant) << "one instant: deeper levels do not help";
  double previous = one_instant;
  for (const auto& [level, instants] : {std::pair{1, 4}, {2, 8}, {3, 16}, {4, 32}}) {
    const double e = error(level, instants);
    EXPECT_LT(e, 0.75 * previous) << "level " << level << ", " << instants << " instants";
    previous = e;
  }
}

// The thin-picket test under motion blur: pickets 0.2 px wide sliding 0.15 px while a 360°
// shutter is open sweep a band 0.35 px wide, and the lattice's columns half a pixel apart
// catch a band exactly when one runs through it (a column's many points look at instants all
// over the shutter), so a fraction 1 − 2 × 0.35 of the pickets is missed: the 1 − 2w of a still
// picket, with w the swept width (docs/adaptive.md has the measured fractions). A minimum
// level of 2 catches them all, as for still ones.
TEST(CornerRefiner, MissesBlurredThinPicketsAsTheirSweptWidthPredicts) {
  constexpr int count = 90;
  constexpr double spacing = 3.37, width = 0.2, sweep = 0.15;
  Scene scene = flat_scene(320, 24, 0.01);
  Fence sliding = pickets(count, width * 0.01, spacing * 0.01, 0.013, {1, 1, 1});
  sliding.velocity = sweep * 0.01 * scene.animation.fps;
  scene.add(sliding);
  auto missed = [&](const AdaptiveSettings& a) {
    const Image image = render_corners(scene, a, 360).image;
    int misses = 0;
    for (int i = 0; i < count; ++i) {
      // The band spans [1.3 + i·spacing, + width + sweep) pixels: its column or the next.
      const double left = 1.3 + i * spacing;
      bool seen = false;
      for (int column = static_cast<int>(std::floor(left));
           column <= static_cast<int>(std::floor(left + width + sweep)); ++column) {
        for (int y = 0; y < 24; ++y) seen |= image.at(column, y).r > scene.background.r + 1e-4f;
      }
      misses += !seen;
    }
    return static_cast<double>(misses) / count;
  };
  const double expected = 1 - 2 * (width + sweep);
  const double in_space_time = missed({.max_level = 3});
  EXPECT_NEAR(in_space_time, expected, 3 * std::sqrt(expected * (1 - expected) / count));
  // One instant a point looks at each column's points once each, and misses more.
  EXPECT_GT(missed({.max_level = 3, .max_instants = 1}), in_space_time);
  EXPECT_EQ(missed({.max_level = 3, .min_level = 2}), 0.0);
}

// In time as the lecture refines in space: a point's instants halve only the gaps where what
// it sees changes, or where a point of its square found a change, so a wide bar sliding 30 px an
// exposure is found at each of its two edges to within one of 64 slots, taking fewer than 0.4
// of the 64 slots on average over the frame, though the bar passes four points in five (the
// uniform doubling this replaced took all 64 at each); and each point's time average is then
// within half a slot of each edge of the exact one, so the frame within 1/64 of the contrast.
TEST(CornerRefiner, InTimeItHalvesOnlyTheGapsWhereWhatAPointSeesChanges) {
  Scene scene = flat_scene(64, 16, 0.01);
  Fence bar = pickets(1, 0.2, 10, 0.05, {1, 1, 1});
  bar.velocity = 0.3 * scene.animation.fps;
  scene.add(bar);
  const AdaptiveRender r = render_corners(scene, {.max_level = 0, .max_instants = 64}, 360);
  EXPECT_LT(static_cast<double>(r.stats.samples), 0.4 * 64 * lattice_positions(64, 16, 0));
  EXPECT_LT(frame_error(r.image, exact_frame(scene, 360)).rmse, 0.9 / 64);
}

// The lattice runs through pixel corners, and so do the edges of the wagon wheel's hub, a
// triangle fan centred on one: Embree's fast traversal let rays exactly on those edges miss
// both triangles, lines of background across the hub. Every pixel wholly inside the hub must
// be the hub's colour.
TEST(CornerRefiner, SeesNoCracksWhereItsLatticeRunsAlongSharedMeshEdges) {
  constexpr int width = 128, height = 72;
  Scene scene = load_scene(testing::source_path("scenes/wagon_wheel.toml"));
  scene.camera.width = width;
  scene.camera.height = height;
  const auto& wheel = scene.object<Wheel>(0);
  const auto& view = std::get<OrthographicProjection>(scene.camera.projection);
  const double hub_pixels = wheel.hub_radius * height / view.height;
  const Image image = render_corners(scene, {.max_level = 3}).image;
  int inside = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // The pixel's farthest corner from the centre, itself a pixel corner.
      const double dx = std::max(std::abs(x - width / 2), std::abs(x + 1 - width / 2));
      const double dy = std::max(std::abs(y - height / 2), std::abs(y + 1 - height / 2));
      if (std::hypot(dx, dy) > hub_pixels - 0.5) continue;
      ++inside;
      EXPECT_EQ(image.at(x, y).r, wheel.hub_color.r) << "pixel " << x << ", " << y;
    }
  }
  EXPECT_GE(inside, 30);
}

// Under an instantaneous shutter an instant is an instant: every point takes one, and the
// frame is the lecture's refiner's, bit for bit, whatever --max-instants says.
TEST(CornerRefiner, AStillFrameIsTheSameWhateverTheInstants) {
  const Scene scene = testing::wheel_scene(2.0, 64, 36);
  EXPECT_EQ(render_corners(scene, {.max_instants = 1}).image,
            render_corners(scene, {.max_instants = 64}).image);
}

// Where nothing moves during the exposure an instant is exact in time too: a still wheel under
// an open shutter is sampled as under a closed one, one instant a point, with the same result.
TEST(CornerRefiner, WhereNothingMovesAnOpenShutterTakesOneInstantAPoint) {
  const Scene scene = testing::wheel_scene(0.0, 64, 36);
  const AdaptiveRender open = render_corners(scene, {}, 360), closed = render_corners(scene, {});
  EXPECT_EQ(open.stats.samples, closed.stats.samples);
  EXPECT_EQ(open.image, closed.image);
}

// The wheel turning fast under an open shutter: the blurred spokes refine, the background
// does not, and at the same number of samples the error against exact is lower than uniform
// n-rooks sampling's.
TEST(ProgressiveRefiner, FollowsTheBlurredSpokesAndBeatsNRooksAtEqualSamples) {
  const Scene scene = testing::wheel_scene(2.0, 160, 90);
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto sobol = make_pattern({.name = "sobol", .dims = 3});
  const BoxFilter box;
  const RenderSettings settings{.width = 160, .height = 90, .seed = 5,
                                .shutter = Shutter::from_angle(360)};
  const ProgressiveRefiner refiner(geometry, *sobol, box, settings,
                                   {.max_spp = 64, .record_map = true});
  FrameStats stats;
  const Image adaptive = refiner.render(3, &stats);
  const Image exact = exact_frame(scene, 360, 3);
  // Camera: height 2.4 world units over 90 pixels; wheel radius 1 at the centre. Blurred
  // pixels are those the exact frame shows neither black nor white.
  const double pixels_per_unit = 90 / 2.4;
  int refined_blur = 0, blurred = 0;
  for (int y = 0; y < 90; ++y) {
    for (int x = 0; x < 160; ++x) {
      const double r = std::hypot(x + 0.5 - 80, y + 0.5 - 45) / pixels_per_unit;
      const float depth = stats.refinement_map.at(x, y).r;
      if (r > 1.1) {
        EXPECT_EQ(depth, 0.0f) << x << "," << y;  // background
      }
      const float e = exact.at(x, y).r;
      if (e > 0.05f && e < 0.95f) {
        ++blurred;
        refined_blur += depth > 0;
      }
    }
  }
  EXPECT_GT(blurred, 1000);
  EXPECT_GT(refined_blur, 0.95 * blurred);
  const double spp = static_cast<double>(stats.samples) / (160 * 90);
  EXPECT_LT(spp, 32);
  const auto n_rooks = make_pattern({.name = "n-rooks", .dims = 3});
  RenderSettings uniform = settings;
  uniform.samples_per_pixel = static_cast<int>(std::ceil(spp));
  const Image rooks = FrameRenderer(geometry, *n_rooks, box, uniform).render(3);
  EXPECT_LT(frame_error(adaptive, exact).rmse, frame_error(rooks, exact).rmse);
}

// Only the variance criterion ends a refining pixel's rounds before max_spp: a loose threshold
// stops more pixels sooner than a tight one, and without it every refining pixel takes all.
TEST(ProgressiveRefiner, TheVarianceCriterionStopsPixelsByTheirStandardError) {
  const Scene scene = testing::wheel_scene(2.0, 64, 36);
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto sobol = make_pattern({.name = "sobol", .dims = 3});
  const BoxFilter box;
  const RenderSettings settings{.width = 64, .height = 36, .shutter = Shutter::from_angle(360)};
  auto samples = [&](RefinementCriteria criteria) {
    const ProgressiveRefiner refiner(geometry, *sobol, box, settings,
                                     {.criteria = criteria, .max_spp = 256});
    FrameStats stats;
    refiner.render(2, &stats);
    return stats.samples;
  };
  RefinementCriteria loose{.contrast = true, .variance = true, .variance_threshold = 0.05};
  RefinementCriteria tight = loose;
  tight.variance_threshold = 0.005;
  RefinementCriteria none_stops = loose;
  none_stops.variance = false;
  EXPECT_LT(samples(loose), samples(tight));
  EXPECT_LT(samples(tight), samples(none_stops));
}

TEST(ProgressiveRefiner, RefusesAPatternThatIsNotProgressive) {
  const Scene scene = testing::wheel_scene(1.0);
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto hammersley = make_pattern({.name = "hammersley", .dims = 3});
  const BoxFilter box;
  try {
    ProgressiveRefiner(geometry, *hammersley, box, {}, {});
    FAIL() << "accepted hammersley";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hammersley is not"), std::string::npos) << e.what();
  }
}

TEST(Adaptive, FramesAreBitIdenticalForAnyThreadCountAndWhateverCameBefore) {
  const Scene scene = testing::wheel_scene(1.5, 96, 54);
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto sobol = make_pattern({.name = "sobol", .dims = 3});
  const BoxFilter box;
  const RenderSettings settings{.width = 96, .height = 54, .seed = 9,
                                .shutter = Shutter::from_angle(270)};
  const CornerRefiner corners(geometry, settings, {.max_level = 3, .jitter_initial = true});
  const ProgressiveRefiner progressive(geometry, *sobol, box, settings, {.max_spp = 32});
  std::vector<Image> frames[2];
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    frames[threads - 1] = {corners.render(4), progressive.render(4)};
  }
  EXPECT_EQ(frames[0][0], frames[1][0]);
  EXPECT_EQ(frames[0][1], frames[1][1]);
  // The corner refiner keeps its threads' lattice stores from frame to frame; what it rendered
  // before must not show in a frame.
  const CornerRefiner after_others(geometry, settings, {.max_level = 3, .jitter_initial = true});
  after_others.render(7);
  after_others.render(1);
  EXPECT_EQ(after_others.render(4), frames[0][0]);
}

TEST(AdaptiveCommand, WritesRefinementMapsAndCountsAndRefusesWhatItCannotDo) {
  testing::TempDir dir;
  const std::string scene = testing::source_path("scenes/wagon_wheel.toml");
  // Small enough that the spokes can reach into every tile.
  const std::string common = "render " + scene + " --resolution 32x18 --frames 30-31 " +
                             "--shutter-angle 180 --integrator adaptive -q ";
  auto r = testing::run_shutter(common + "--refinement-map " + (dir / "map_%04d.png") +
                                " --stats " + (dir / "stats.json") + " -o " +
                                (dir / "f_%04d.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"map_0030.png", "map_0031.png", "f_0030.exr", "f_0031.exr"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  }
  std::ifstream stats(dir / "stats.json");
  const std::string text((std::istreambuf_iterator<char>(stats)), {});
  // Possible: every lattice position at level 3 of every 16x16 tile (tiles 16 or 2 rows high),
  // each at up to the default instants under the open shutter.
  const std::uint64_t possible = AdaptiveSettings{}.max_instants * 2 *
                                 (lattice_positions(16, 16, 3) + lattice_positions(16, 2, 3));
  EXPECT_NE(text.find("\"possible_samples\": " + std::to_string(possible)), std::string::npos)
      << text.substr(0, 2000);
  r = testing::run_shutter(common + "--filter tent -o " + (dir / "g_%04d.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("needs --filter box"), std::string::npos) << r.output;
  r = testing::run_shutter(common + "--refiner progressive --pattern hammersley -o " +
                           (dir / "h_%04d.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("hammersley is not"), std::string::npos) << r.output;
  r = testing::run_shutter(common + "--refinement-map " + (dir / "one.png") + " -o " +
                           (dir / "k_%04d.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("give a pattern"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shutter
