#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "analysis/image_metrics.h"
#include "frame_comparison.h"
#include "golden_cases.h"
#include "io/image_file.h"
#include "objects/scene_loader.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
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

// Why a frame is not its golden frame.
struct GoldenFailure {
  std::string message;
  bool within_noise = false;  // as far as a change of seed would move it, no further
};

// Why `frame` fails its golden frame, or nothing when it is bit-identical. A failing frame also
// leaves its difference image (10x) in golden_diffs/ under the test's working directory.
std::optional<GoldenFailure> golden_failure(const GoldenCase& c, std::int64_t frame,
                                            const Image& image) {
  const std::string golden_path = frame_file(c.golden_directory(), frame);
  if (!std::filesystem::exists(golden_path)) {
    return GoldenFailure{golden_path + " is missing: run scripts/update-golden.sh"};
  }
  const Image golden = read_image(golden_path);
  const FrameError error = frame_error(image, golden);
  if (!error.finite()) {
    return GoldenFailure{c.name + " frame " + std::to_string(frame) + ": " +
                         std::to_string(error.nonfinite_a) + " pixels are NaN or infinite"};
  }
  const auto bytes = static_cast<std::size_t>(image.width()) * image.height() * sizeof(Color);
  if (image.width() == golden.width() && image.height() == golden.height() &&
      std::memcmp(image.data(), golden.data(), bytes) == 0) {
    return std::nullopt;
  }
  const auto result = testing::compare_frames(image, golden, GoldenCase::pixel_tolerance);
  std::filesystem::create_directories("golden_diffs");
  const std::string diff = numbered("golden_diffs/" + c.name + "_frame_", frame);
  testing::write_difference(diff, image, golden);
  const bool within_noise =
      result.rmse <= c.rmse_tolerance && result.failing_fraction <= c.failing_fraction_tolerance;
  char text[320];
  std::snprintf(text, sizeof text,
                "frame %lld is not bit-identical to its golden frame; it is %s the seed-to-seed "
                "noise: RMSE %.5f (noise %g), %.2f%% of pixels off by more than %g (noise "
                "%.2f%%), worst %.4f at pixel (%d, %d); difference (x10) in ",
                static_cast<long long>(frame), within_noise ? "within" : "beyond", result.rmse,
                c.rmse_tolerance, 100 * result.failing_fraction, GoldenCase::pixel_tolerance,
                100 * c.failing_fraction_tolerance, result.max_error, result.max_x, result.max_y);
  return GoldenFailure{c.name + " " + text + std::filesystem::absolute(diff).string(),
                       within_noise};
}

class GoldenRegression : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenRegression, EveryFrameMatchesItsGoldenAndTheExactReference) {
  const GoldenCase& c = GetParam();
  testing::TempDir dir;
  const auto render = testing::run_shutter(c.render_command() + " -o " + (dir / "frame_%04d.exr"));
  ASSERT_EQ(render.status, 0) << render.output;
  // Off the goldens' CPU (golden_cases.h golden_cpu) a frame need only be within the noise.
  const bool goldens_cpu = testing::this_cpu() == testing::golden_cpu();
  for (std::int64_t f = c.first_frame(); f <= c.last_frame(); ++f) {
    if (const auto failure = golden_failure(c, f, read_image(frame_file(dir.path(), f)))) {
      if (goldens_cpu || !failure->within_noise) {
        ADD_FAILURE() << failure->message;
      } else {
        std::printf("%s (this CPU, %s, is not the goldens', %s: allowed)\n",
                    failure->message.c_str(), testing::this_cpu().c_str(),
                    testing::golden_cpu().c_str());
      }
    }
  }
  if (!c.exact_tolerance) return;
  const auto exact = testing::run_shutter(c.render_command() + " --integrator exact -o " +
                                          (dir / "exact_%04d.exr"));
  ASSERT_EQ(exact.status, 0) << exact.output;
  for (std::int64_t f = c.first_frame(); f <= c.last_frame(); ++f) {
    const Image frame = read_image(frame_file(dir.path(), f));
    const Image reference = read_image(numbered(dir / "exact_", f));
    const FrameError error = frame_error(frame, reference);
    EXPECT_TRUE(error.finite()) << c.name << " frame " << f << " or its exact reference";
    EXPECT_LE(error.rmse, *c.exact_tolerance) << c.name << " frame " << f << " against exact";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenRegression, ::testing::ValuesIn(testing::read_golden_cases()),
                         [](const auto& info) { return info.param.name; });

// The regression test's reason to exist: a sampler that loses its time coordinate (every
// sample at the shutter's opening) must fail every frame, and the report must tell it from
// seed noise: within the noise on the first frame, where the wheel has barely started to turn
// (0.5 degrees in the frame), beyond it wherever the wheel moves.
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

TEST(GoldenRegressionGuard, ABrokenTimeAxisFailsEveryFrameAndBeyondNoiseWhereTheWheelMoves) {
  const auto cases = testing::read_golden_cases();
  const auto it = std::ranges::find(cases, std::string("wagon_wheel_open"), &GoldenCase::name);
  ASSERT_NE(it, cases.end());
  const GoldenCase& c = *it;
  const Scene scene = load_scene(testing::source_path(c.arguments.front()));
  EmbreeDevice device(c.option("--embree-isa"));
  SceneGeometry geometry(device, scene);
  const auto jittered = make_pattern({.name = c.option("--pattern"), .dims = 3});
  const TimeAtOpening broken(*jittered);
  const auto filter = make_filter("box");
  int width = 0, height = 0;
  ASSERT_EQ(std::sscanf(c.option("--resolution").c_str(), "%dx%d", &width, &height), 2);
  const RenderSettings settings{
      .width = width,
      .height = height,
      .samples_per_pixel = std::stoi(c.option("--spp")),
      .seed = std::stoull(c.option("--seed")),
      .shutter = Shutter(0, std::stod(c.option("--shutter-angle")) / 360)};
  const FrameRenderer good(geometry, *jittered, *filter, settings);
  const FrameRenderer bad(geometry, broken, *filter, settings);
  for (std::int64_t f = c.first_frame(); f <= c.last_frame(); ++f) {
    const auto good_failure = golden_failure(c, f, good.render(f));
    EXPECT_FALSE(good_failure) << good_failure->message;
    const auto failure = golden_failure(c, f, bad.render(f));
    ASSERT_TRUE(failure) << "frame " << f;
    EXPECT_EQ(failure->within_noise, f == c.first_frame()) << failure->message;
  }
}

}  // namespace
}  // namespace shutter
