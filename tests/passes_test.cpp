// Compositing passes (issue 20): motion vectors, Cryptomatte mattes, sample counts and depth,
// checked against closed forms (a sliding fence's vectors, a turning wheel's chords), against
// the beauty they were rendered with, and against the exact integrator's coverage.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "core/pass_set.h"
#include "io/image_file.h"
#include "filter/pixel_filter.h"
#include "io/cryptomatte.h"
#include "objects/fence.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"
#include "render/integrator_registry.h"
#include "render/part.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

struct PassRender {
  std::string integrator = "pattern";
  std::string refiner = "progressive";
  std::string filter = "box";
  int spp = 64;
  Shutter shutter = Shutter::from_angle(180);
  PassSet passes{.vectors = true, .cryptomatte = true, .samples = true, .depth = true};
};

RenderedFrame render_passes(const Scene& scene, std::int64_t frame, const PassRender& r) {
  EmbreeDevice device;
  const SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = "sobol", .dims = 3});
  const auto filter = make_filter(r.filter, std::nullopt);
  AdaptiveSettings adaptive;
  adaptive.refiner = r.refiner;
  adaptive.max_spp = 64;
  RenderSettings settings;
  settings.width = scene.camera.width;
  settings.height = scene.camera.height;
  settings.samples_per_pixel = r.spp;
  settings.shutter = r.shutter;
  settings.passes = r.passes;
  const IntegratorSetup setup{.geometry = geometry,
                              .pattern = *pattern,
                              .filter = *filter,
                              .settings = settings,
                              .adaptive = adaptive};
  return make_integrator(r.integrator, setup)->render_frame(frame);
}

// The wagon wheel with parts of three colours over a fourth, at 96x54.
Scene coloured_wheel(double speed) {
  Scene scene = testing::wheel_scene(speed, 96, 54);
  scene.background = {0.1f, 0.2f, 0.3f};
  auto& wheel = dynamic_cast<Wheel&>(*scene.objects[0]);
  wheel.hub_color = {0.8f, 0.4f, 0.2f};
  wheel.spoke_color = {0.9f, 0.9f, 0.7f};
  wheel.rim_color = {0.3f, 0.9f, 0.5f};
  wheel.hub_radius = 0.4;  // 9 pixels: many see nothing else
  return scene;
}

Color part_color(const Scene& scene, std::uint32_t object) {
  const auto& wheel = dynamic_cast<const Wheel&>(*scene.objects[0]);
  const Color colors[] = {scene.background, wheel.hub_color, wheel.rim_color, wheel.spoke_color};
  return colors[object];
}

TEST(Cryptomatte, HashesAsBlenderDoes) {
  // What Blender 3.4 wrote into the header of its own Cycles render of an object "mover" on
  // the view layer "ViewLayer": the manifest entry and the layer's metadata key.
  EXPECT_EQ(cryptomatte_hex(cryptomatte_id("mover")), "e3836a1b");
  const auto metadata = cryptomatte_metadata("ViewLayer.CryptoObject", {"", "mover"});
  EXPECT_EQ(metadata[0].first, "cryptomatte/542cafa/name");
  EXPECT_EQ(metadata[3].second, R"({"mover":"e3836a1b"})");
}

TEST(Cryptomatte, IdsAreNeverNanInfinityOrDenormal) {
  for (int i = 0; i < 20000; ++i) {
    const float id = cryptomatte_id("part" + std::to_string(i));
    EXPECT_TRUE(std::isnormal(id)) << i;
  }
}

TEST(Passes, MatteNamesDropTheBrackets) {
  EXPECT_EQ(matte_name("wheel[0].spokes"), "wheel0/spokes");
  EXPECT_EQ(matte_name("fence[12].pickets"), "fence12/pickets");
  EXPECT_EQ(matte_name("checkerboard[1]"), "checkerboard1");
}

TEST(Passes, ListsParseAndUnknownNamesAreRefusedWithTheNearest) {
  EXPECT_EQ(parse_passes("beauty"), PassSet{});
  EXPECT_EQ(parse_passes("beauty,vectors,samples"), (PassSet{.vectors = true, .samples = true}));
  try {
    parse_passes("beauty,vector");
    FAIL() << "accepted an unknown pass";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vectors"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_passes("beauty,,vectors"), InputError);
}

// With every part flat-coloured, a pixel is the background plus each part's coverage times its
// colour less the background's: the mattes and the beauty come from the same samples and
// weights. Where no sky is seen the coverages sum to 1. Mitchell's negative lobes included.
void expect_mattes_rebuild_the_beauty(const PassRender& r) {
  const Scene scene = coloured_wheel(3);
  const RenderedFrame out = render_passes(scene, 2, r);
  int covered = 0;
  for (int y = 0; y < out.beauty.height(); ++y) {
    for (int x = 0; x < out.beauty.width(); ++x) {
      const MatteRanks& ranks = out.passes.mattes[static_cast<std::size_t>(y) * 96 + x];
      Color rebuilt = scene.background;
      double total = 0;
      for (const PartShare& s : ranks) {
        rebuilt += (part_color(scene, s.object) - scene.background) * s.coverage;
        total += s.coverage;
      }
      const Color& beauty = out.beauty.at(x, y);
      EXPECT_NEAR(rebuilt.r, beauty.r, 1e-4) << x << "," << y;
      EXPECT_NEAR(rebuilt.g, beauty.g, 1e-4) << x << "," << y;
      EXPECT_NEAR(rebuilt.b, beauty.b, 1e-4) << x << "," << y;
      // Within the hub every sample sees the hub.
      // Within the hub, less the widest filter's reach and half a pixel's diagonal.
      if (std::hypot(x + 0.5 - 48, y + 0.5 - 27) < 0.4 * 22.5 - 3) {
        EXPECT_NEAR(total, 1.0, 1e-6) << x << "," << y;
        ++covered;
      }
    }
  }
  EXPECT_GT(covered, 10);
}

TEST(Passes, MattesTimesColoursRebuildTheBeauty) {
  expect_mattes_rebuild_the_beauty({});
  expect_mattes_rebuild_the_beauty({.filter = "mitchell"});
  expect_mattes_rebuild_the_beauty({.integrator = "exact", .passes = {.cryptomatte = true}});
  expect_mattes_rebuild_the_beauty({.integrator = "adaptive", .passes = {.cryptomatte = true}});
}

// The spokes' matte from 1024 Sobol' samples converges to the exact integrator's coverage.
TEST(Passes, SampledMattesConvergeToTheExactCoverage) {
  const Scene scene = coloured_wheel(3);
  const RenderedFrame exact =
      render_passes(scene, 2, {.integrator = "exact", .passes = {.cryptomatte = true}});
  const RenderedFrame sampled = render_passes(scene, 2, {.spp = 1024});
  auto spokes = [](const MatteRanks& ranks) {
    for (const PartShare& s : ranks) {
      if (s.object == 3) return static_cast<double>(s.coverage);
    }
    return 0.0;
  };
  double squares = 0, spoke_pixels = 0;
  for (std::size_t i = 0; i < exact.passes.mattes.size(); ++i) {
    const double e = spokes(exact.passes.mattes[i]), s = spokes(sampled.passes.mattes[i]);
    squares += (e - s) * (e - s);
    spoke_pixels += e > 0;
  }
  EXPECT_GT(spoke_pixels, 200);
  EXPECT_LT(std::sqrt(squares / exact.passes.mattes.size()), 2e-3);
}

// A fence sliding at v world units a second moves v / fps · pixels-per-unit pixels a frame,
// the same forward as backward, in every pixel that sees only pickets; the sky does not move.
TEST(Passes, SlidingFenceVectorsAreItsVelocity) {
  Scene scene = testing::wheel_scene(0, 64, 36);
  scene.objects.clear();
  Fence fence;
  fence.pickets = 1;
  fence.picket_width = 1.2;
  fence.height = 1;
  fence.origin = {-0.6, -0.5, 0};
  fence.velocity = 0.6;
  scene.add(fence);
  const double pixels_per_unit = 36 / 2.4, expected = 0.6 / 24 * pixels_per_unit;
  for (const auto& [integrator, shutter] :
       {std::pair{"pattern", Shutter::from_angle(0)}, std::pair{"pattern", Shutter::from_angle(360)},
        std::pair{"adaptive", Shutter::from_angle(360)}}) {
    const RenderedFrame out = render_passes(scene, 3, {.integrator = integrator, .shutter = shutter});
    int pickets = 0;
    for (std::size_t i = 0; i < out.passes.vectors.size(); ++i) {
      const MotionVector& v = out.passes.vectors[i];
      const float coverage = out.passes.mattes[i][0].coverage;
      if (coverage == 0) {
        EXPECT_EQ(v.forward_u, 0.0f);
        EXPECT_EQ(v.backward_u, 0.0f);
      } else if (coverage == 1) {
        EXPECT_NEAR(v.forward_u, expected, 1e-5);
        EXPECT_NEAR(v.backward_u, -expected, 1e-5);
        EXPECT_NEAR(v.forward_v, 0, 1e-5);
        ++pickets;
      }
    }
    EXPECT_GT(pickets, 100);
  }
}

// A point of a wheel turning θ a frame moves along the chord (R(θ) − I)(p − c) to the next
// frame and (R(−θ) − I)(p − c) from the previous one. Each sample's vectors start where it saw
// the surface, so whatever the shutter a pixel seen whole by the wheel has the chords of its
// samples' mean position, the pixel's centre, +v up. The progressive refiner's pixels that
// do not refine have only their 4 initial Sobol' points, whose mean lies within 1/8 pixel of
// the centre along each axis, and the chord's matrix has norm 2 sin(θ/2) = 0.77: within 0.14.
TEST(Passes, TurningWheelVectorsAreItsChords) {
  const double speed = 3;  // rev/s: 45° a frame
  const Scene scene = coloured_wheel(speed);
  const double theta = 2 * std::numbers::pi * speed / 24;
  struct Case {
    const char* integrator;
    Shutter shutter;
    double tolerance;
  };
  for (const Case& c : {Case{"pattern", Shutter::from_angle(0), 0.02},
                        Case{"pattern", Shutter::from_angle(180), 0.02},
                        Case{"adaptive", Shutter::from_angle(180), 0.14}}) {
    const RenderedFrame out =
        render_passes(scene, 2, {.integrator = c.integrator, .spp = 256, .shutter = c.shutter});
    int checked = 0;
    for (int y = 0; y < 54; ++y) {
      for (int x = 0; x < 96; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * 96 + x;
        if (out.passes.mattes[i][0].coverage + out.passes.mattes[i][1].coverage < 1 - 1e-6) {
          continue;  // sees sky
        }
        const MotionVector& v = out.passes.vectors[i];
        const double rx = x + 0.5 - 48, ry = 27 - (y + 0.5);  // from the centre, +y up
        for (const double sign : {1.0, -1.0}) {
          const double cos = std::cos(sign * theta), sin = std::sin(sign * theta);
          const float u = sign > 0 ? v.forward_u : v.backward_u;
          const float w = sign > 0 ? v.forward_v : v.backward_v;
          EXPECT_NEAR(u, (cos - 1) * rx - sin * ry, c.tolerance) << x << "," << y;
          EXPECT_NEAR(w, sin * rx + (cos - 1) * ry, c.tolerance) << x << "," << y;
        }
        ++checked;
      }
    }
    EXPECT_GT(checked, 200);
  }
}

TEST(Passes, SampleCountsAreWhatWasTraced) {
  const Scene scene = coloured_wheel(3);
  const RenderedFrame fixed = render_passes(scene, 2, {.spp = 16});
  for (float n : fixed.passes.samples) EXPECT_EQ(n, 16.0f);
  const PassRender adaptive{.integrator = "adaptive", .passes = {.samples = true}};
  const RenderedFrame refined = render_passes(scene, 2, adaptive);
  double total = 0;
  float fewest = 1e9f, most = 0;
  for (float n : refined.passes.samples) {
    total += n;
    fewest = std::min(fewest, n);
    most = std::max(most, n);
  }
  EXPECT_EQ(fewest, 4.0f);  // --initial-spp's default
  EXPECT_EQ(most, 64.0f);   // --max-spp
  EXPECT_GT(total, 96 * 54);
  EXPECT_LT(total, 96 * 54 * 64);
}

TEST(Passes, DepthIsTheNearestSurfaceAndTheSkyIsFar) {
  const Scene scene = coloured_wheel(3);
  for (const char* integrator : {"pattern", "adaptive"}) {
    const RenderedFrame out =
        render_passes(scene, 2, {.integrator = integrator, .passes = {.depth = true}});
    EXPECT_EQ(out.passes.depth.front(), sky_depth);  // a corner, outside the wheel
    EXPECT_FLOAT_EQ(out.passes.depth[27 * 96 + 48], Camera::orthographic_start_z);  // the hub
  }
}

void expect_same_passes(const FramePasses& one, const FramePasses& two) {
  ASSERT_EQ(one.mattes.size(), two.mattes.size());
  for (std::size_t i = 0; i < one.mattes.size(); ++i) {
    for (int k = 0; k < matte_ranks; ++k) {
      EXPECT_EQ(one.mattes[i][k].object, two.mattes[i][k].object);
      EXPECT_EQ(one.mattes[i][k].coverage, two.mattes[i][k].coverage);
    }
    EXPECT_EQ(one.vectors[i].forward_u, two.vectors[i].forward_u);
    EXPECT_EQ(one.vectors[i].backward_v, two.vectors[i].backward_v);
    EXPECT_EQ(one.depth[i], two.depth[i]);
    EXPECT_EQ(one.samples[i], two.samples[i]);
  }
}

TEST(Passes, AreBitIdenticalForAnyThreadCount) {
  const Scene scene = coloured_wheel(3);
  for (const char* integrator : {"pattern", "adaptive"}) {
    auto passes = [&](int threads) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      return render_passes(scene, 2, {.integrator = integrator}).passes;
    };
    expect_same_passes(passes(1), passes(2));
  }
}

TEST(Passes, IntegratorsRefuseThePassesTheyCannotWriteWithTheReason) {
  const Scene scene = coloured_wheel(3);
  auto refusal = [&](const PassRender& r) {
    try {
      render_passes(scene, 2, r);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal({.integrator = "exact", .passes = {.samples = true}}).find("no samples"),
            std::string::npos);
  EXPECT_NE(refusal({.integrator = "exact", .passes = {.vectors = true}}).find("vectors"),
            std::string::npos);
  EXPECT_NE(refusal({.integrator = "adaptive", .refiner = "corners",
                     .passes = {.cryptomatte = true}})
                .find("lattice corners"),
            std::string::npos);
  EXPECT_EQ(refusal({.integrator = "exact", .passes = {.cryptomatte = true}}), "");
  EXPECT_EQ(refusal({.integrator = "adaptive"}), "");  // the progressive refiner writes them all
}

TEST(Passes, CommandRefusesThemForAVideoOrAnUnknownName) {
  testing::TempDir dir;
  const std::string scene = testing::source_path("scenes/wagon_wheel.toml");
  testing::expect_refused("render " + scene + " --frames 0 --passes vectors -o " + dir / "w.mp4",
                          "-o name_%04d.exr");
  testing::expect_refused("render " + scene + " --frames 0 --passes vector -o " +
                              dir / "w_%04d.exr",
                          "vectors");
  EXPECT_FALSE(std::filesystem::exists(dir / "w.mp4"));
}

// The command writes the beauty and every pass into one EXR whose beauty is the beauty-only
// render's; what a compositor reads of it is tests/compositor/'s.
TEST(Passes, CommandWritesThemBesideTheSameBeauty) {
  testing::TempDir dir;
  const std::string render = "render " + testing::source_path("scenes/wagon_wheel.toml") +
                             " -q --frames 40 --resolution 48x27 --shutter-angle 180 "
                             "--pattern sobol -o ";
  ASSERT_EQ(testing::run_shutter(render + dir / "p_%04d.exr" +
                                 " --passes beauty,vectors,cryptomatte,samples,depth")
                .status,
            0);
  ASSERT_EQ(testing::run_shutter(render + dir / "b_%04d.exr").status, 0);
  EXPECT_TRUE(read_image(dir / "p_0040.exr") == read_image(dir / "b_0040.exr"));
  EXPECT_GT(std::filesystem::file_size(dir / "p_0040.exr"),
            4 * std::filesystem::file_size(dir / "b_0040.exr"));
}

}  // namespace
}  // namespace shutter
