#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <cstdio>
#include <optional>

#include "frame_comparison.h"
#include "golden_cases.h"
#include "io/image_file.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
#include "scene/scene_loader.h"
#include "test_support.h"

namespace shutter {
namespace {

using testing::GoldenCase;

std::string numbered(const std::string& prefix, std::int64_t frame) {
  char number[32];
  std::snprintf(number, sizeof number, "%04lld.exr", static_cast<long long>(frame));
  return prefix + number;
}

std::string frame_file(const std::string& directory, std::int64_t frame) {
  return numbered(directory + "/frame_", frame);
}

std::pair<std::int64_t, std::int64_t> frame_bounds(const GoldenCase& c) {
  const auto dash = c.frames.find('-');
  return {std::stoll(c.frames.substr(0, dash)), std::stoll(c.frames.substr(dash + 1))};
}

// Why `frame` fails its golden frame, or nothing when it passes. A failing frame also leaves
// its difference image (10x) in golden_diffs/ under the test's working directory.
std::optional<std::string> golden_failure(const GoldenCase& c, std::int64_t frame,
                                          const Image& image) {
  const std::string golden_path = frame_file(c.golden_directory(), frame);
  if (!std::filesystem::exists(golden_path)) {
    return golden_path + " is missing: run scripts/update-golden.sh";
  }
  const Image golden = read_image(golden_path);
  const auto result = testing::compare_frames(image, golden, GoldenCase::pixel_tolerance);
  if (result.rmse <= c.rmse_tolerance &&
      result.failing_fraction <= c.failing_fraction_tolerance) {
    return std::nullopt;
  }
  std::filesystem::create_directories("golden_diffs");
  const std::string diff = numbered("golden_diffs/" + c.name + "_frame_", frame);
  testing::write_difference(diff, image, golden);
  char text[256];
  std::snprintf(text, sizeof text,
                "frame %lld: RMSE %.5f (allowed %g), %.2f%% of pixels off by more than %g "
                "(allowed %.2f%%), worst %.4f at pixel (%d, %d); difference (x10) in ",
                static_cast<long long>(frame), result.rmse, c.rmse_tolerance,
                100 * result.failing_fraction, GoldenCase::pixel_tolerance,
                100 * c.failing_fraction_tolerance, result.max_error, result.max_x,
                result.max_y);
  return c.name + " " + text + std::filesystem::absolute(diff).string();
}

class GoldenRegression : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenRegression, EveryFrameMatchesItsGoldenAndTheExactReference) {
  const GoldenCase& c = GetParam();
  testing::TempDir dir;
  const auto render = testing::run_shutter(c.render_arguments() + " -o " +
                                           (dir / "frame_%04d.exr"));
  ASSERT_EQ(render.status, 0) << render.output;
  const auto [first, last] = frame_bounds(c);
  for (std::int64_t f = first; f <= last; ++f) {
    if (const auto failure = golden_failure(c, f, read_image(frame_file(dir.path(), f)))) {
      ADD_FAILURE() << *failure;
    }
  }
  if (!c.exact_tolerance) return;
  const auto exact = testing::run_shutter(c.render_arguments() + " --integrator exact -o " +
                                          (dir / "exact_%04d.exr"));
  ASSERT_EQ(exact.status, 0) << exact.output;
  for (std::int64_t f = first; f <= last; ++f) {
    const Image frame = read_image(frame_file(dir.path(), f));
    const Image reference = read_image(numbered(dir / "exact_", f));
    const double rmse = testing::compare_frames(frame, reference, 1).rmse;
    EXPECT_LE(rmse, *c.exact_tolerance) << c.name << " frame " << f << " against exact";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenRegression, ::testing::ValuesIn(testing::read_golden_cases()),
                         [](const auto& info) { return info.param.name; });

// The regression test's reason to exist: a sampler that loses its time coordinate (every
// sample at the shutter's opening) must fail the frames where the wheel moves and pass the
// first, where it has barely started to turn (0.5 degrees in the frame).
class TimeAtOpening final : public BasicPattern {
 public:
  explicit TimeAtOpening(const Pattern& inner)
      : BasicPattern("broken", 3, inner.traits()), inner_(inner) {}
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override {
    const std::size_t placed = inner_.generate(key, out);
    for (auto& p : out.first(placed)) p.t = 0;
    return placed;
  }

 private:
  const Pattern& inner_;
};

TEST(GoldenRegressionGuard, ABrokenTimeAxisFailsExactlyTheFramesWithMotion) {
  const auto cases = testing::read_golden_cases();
  const auto it = std::ranges::find(cases, std::string("wagon_wheel_open"), &GoldenCase::name);
  ASSERT_NE(it, cases.end());
  const GoldenCase& c = *it;
  const Scene scene = load_scene(testing::source_path("scenes/" + c.scene + ".toml"));
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto jittered = make_pattern({.name = "jittered", .dims = 3});
  const TimeAtOpening broken(*jittered);
  const auto filter = make_filter("box");
  const RenderSettings settings{.width = GoldenCase::width, .height = GoldenCase::height,
                                .samples_per_pixel = c.spp, .seed = GoldenCase::seed,
                                .shutter = Shutter(0, c.shutter_angle / 360)};
  const FrameRenderer good(geometry, *jittered, *filter, settings);
  const FrameRenderer bad(geometry, broken, *filter, settings);
  const auto [first, last] = frame_bounds(c);
  for (std::int64_t f = first; f <= last; ++f) {
    EXPECT_EQ(golden_failure(c, f, good.render(f)), std::nullopt) << "frame " << f;
    const auto failure = golden_failure(c, f, bad.render(f));
    EXPECT_EQ(failure.has_value(), f != first) << "frame " << f << ": " << failure.value_or("");
  }
}

}  // namespace
}  // namespace shutter
