#include <gtest/gtest.h>

#include <unordered_set>
#include <tbb/global_control.h>

#include "io/image_file.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
#include "objects/scene_loader.h"
#include "core/hash.h"
#include "test_support.h"

namespace shutter {
namespace {

std::vector<Image> render_frames(const Scene& scene, const PatternSpec& spec, double shutter_angle,
                                 int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern(spec);
  BoxFilter filter;
  FrameRenderer renderer(geometry, *pattern, filter,
                         {.width = 70, .height = 42, .samples_per_pixel = 8, .seed = 5,
                          .shutter = Shutter::from_angle(shutter_angle)});
  std::vector<Image> frames;
  for (int f = 0; f < 3; ++f) frames.push_back(renderer.render(f));
  return frames;
}

class Determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(Determinism, OneAndTwoThreadsGiveBitIdenticalFrames) {
  const Scene scene = load_scene(testing::source_path("scenes/" + GetParam() + ".toml"));
  // The default, auto shaped to motion, measures its model's verdicts on whichever thread
  // first asks for a cell.
  for (const PatternSpec& spec : {PatternSpec{.name = "random"}, PatternSpec{.name = "jittered"},
                                  PatternSpec{.name = "auto", .space_time = SpaceTime::Motion}}) {
    const auto one = render_frames(scene, spec, 360, 1);
    const auto two = render_frames(scene, spec, 360, 2);
    for (std::size_t f = 0; f < one.size(); ++f) {
      EXPECT_TRUE(one[f] == two[f]) << spec.name << " frame " << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Determinism,
                         ::testing::Values("wagon_wheel", "picket_fence", "checkerboard"));

// Every pixel of every frame draws its own points: keys never repeat across a frame's pixels,
// nor between frames or seeds.
TEST(Determinism, EveryPixelFrameAndSeedHasAKeyOfItsOwn) {
  std::unordered_set<std::uint64_t> keys;
  std::size_t count = 0;
  for (std::uint64_t seed : {0u, 1u}) {
    for (std::int64_t frame : {0, 1, 2, 1000}) {
      for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 96; ++x, ++count) keys.insert(pixel_key(seed, frame, x, y));
      }
    }
  }
  EXPECT_EQ(keys.size(), count);
}

TEST(Determinism, AFrameRangeEqualsTheSameFramesOfALongerRun) {
  testing::TempDir dir;
  const std::string scene = testing::source_path("scenes/wagon_wheel.toml");
  const std::string common = " --resolution 80x45 --spp 4 --shutter-angle 270 --seed 9 -q ";
  auto r = testing::run_shutter("render " + scene + common + "--frames 0-3 --threads 1 -o " +
                                (dir / "short_%04d.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = testing::run_shutter("render " + scene + common + "--frames 0-7 --threads 2 -o " +
                           (dir / "long_%04d.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (int f = 0; f < 4; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "_%04d.exr", f);
    const Image a = read_image(dir / ("short" + std::string(name)));
    const Image b = read_image(dir / ("long" + std::string(name)));
    EXPECT_TRUE(a == b) << "frame " << f;
  }
  // And a different seed does change the frames.
  r = testing::run_shutter("render " + scene +
                           " --resolution 80x45 --spp 4 --shutter-angle 270 --seed 10 -q "
                           "--frames 1 -o " + (dir / "other_%04d.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(read_image(dir / "other_0001.exr") == read_image(dir / "short_0001.exr"));
}

}  // namespace
}  // namespace shutter
