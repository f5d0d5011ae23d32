#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/image_metrics.h"
#include "io/image_file.h"
#include "test_support.h"

namespace shutter {
namespace {

Image ramp(int w, int h, float offset) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) image.at(x, y) = {x / float(w) + offset, y / float(h), 0.25f};
  }
  return image;
}

TEST(Metrics, AnImageAgainstItselfHasNoErrorAndInfinitePsnr) {
  const Image a = ramp(20, 10, 0);
  const FrameError e = frame_error(a, a);
  EXPECT_EQ(e.rmse, 0);
  EXPECT_TRUE(std::isinf(e.psnr));
  EXPECT_EQ(e.relmse, 0);
}

TEST(Metrics, KnownOffsetGivesKnownErrors) {
  Image a(4, 4), b(4, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      a.at(x, y) = {0.6f, 0.6f, 0.6f};
      b.at(x, y) = {0.5f, 0.5f, 0.5f};
    }
  }
  const FrameError e = frame_error(a, b);
  EXPECT_NEAR(e.rmse, 0.1, 1e-6);
  EXPECT_NEAR(e.psnr, 20.0, 1e-4);
  EXPECT_NEAR(e.relmse, 0.01 / 0.26, 1e-6);
}

TEST(Metrics, FlickerIsZeroAgainstItselfAndSeesChangesTheReferenceDoesNotMake) {
  SequenceError same, steady;
  for (int f = 0; f < 5; ++f) {
    const Image moving = ramp(8, 8, 0.05f * f);
    same.add(moving, moving);
    // A blinking A against a constant reference: each step changes by ±0.1 in every channel.
    const Image blink = ramp(8, 8, f % 2 ? 0.1f : 0.0f);
    steady.add(blink, ramp(8, 8, 0));
  }
  EXPECT_EQ(same.flicker(), 0);
  EXPECT_EQ(same.overall().rmse, 0);
  // Only the red channel changes: RMS over the three channels is 0.1 / sqrt(3).
  EXPECT_NEAR(steady.flicker(), 0.1 / std::sqrt(3.0), 1e-6);
}

TEST(Metrics, NonFinitePixelsAreCountedPerInputAndLeaveNoErrorToPass) {
  Image a = ramp(8, 4, 0), b = ramp(8, 4, 0);
  a.at(1, 1).g = std::numeric_limits<float>::quiet_NaN();
  a.at(2, 3).r = std::numeric_limits<float>::infinity();
  b.at(5, 0).b = -std::numeric_limits<float>::infinity();
  const FrameError e = frame_error(a, b);
  EXPECT_EQ(e.nonfinite_a, 2u);
  EXPECT_EQ(e.nonfinite_b, 1u);
  EXPECT_FALSE(e.finite());
  EXPECT_FALSE(e.rmse <= 1.0) << e.rmse;  // NaN: no threshold passes
  EXPECT_TRUE(std::isnan(e.psnr)) << e.psnr;
  SequenceError sequence;
  sequence.add(a, b);
  sequence.add(b, b);
  EXPECT_EQ(sequence.overall().nonfinite_a, 3u);
  EXPECT_EQ(sequence.overall().nonfinite_b, 2u);
  EXPECT_FALSE(sequence.overall().finite());
}

// An all-NaN frame against a good one: exit 3 with or without --max-rmse, counted in the table
// and in JSON, where its RMSE is null and its count says why.
TEST(Compare, ANonFinitePixelInEitherInputFailsTheComparison) {
  testing::TempDir dir;
  Image nan(16, 8);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 16; ++x) nan.at(x, y).r = std::numeric_limits<float>::quiet_NaN();
  }
  write_image(dir / "good.exr", ramp(16, 8, 0));
  write_image(dir / "nan.exr", nan);
  for (const std::string gate : {"", " --max-rmse 1"}) {
    auto r = testing::run_shutter("compare " + (dir / "nan.exr") + " " + (dir / "good.exr") + gate);
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("has 128 and"), std::string::npos) << r.output;
    r = testing::run_shutter("compare " + (dir / "good.exr") + " " + (dir / "nan.exr") + gate +
                             " --json");
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("\"nonfinite_b\": 128"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("\"rmse\": null"), std::string::npos) << r.output;
  }
}

TEST(Compare, CommandReportsTablesJsonAndGatesOnMaxRmse) {
  testing::TempDir dir;
  write_image(dir / "a_0000.exr", ramp(16, 8, 0));
  write_image(dir / "a_0001.exr", ramp(16, 8, 0.1f));
  write_image(dir / "b_0000.exr", ramp(16, 8, 0));
  write_image(dir / "b_0001.exr", ramp(16, 8, 0));
  auto r = testing::run_shutter("compare '" + (dir / "a_%04d.exr") + "' '" + (dir / "a_%04d.exr") +
                                "' --json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\"psnr\": null"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"flicker\": 0.0"), std::string::npos) << r.output;
  r = testing::run_shutter("compare '" + (dir / "a_%04d.exr") + "' '" + (dir / "b_%04d.exr") +
                           "' --max-rmse 0.01");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("exceeds --max-rmse"), std::string::npos) << r.output;
  r = testing::run_shutter("compare " + (dir / "a_0000.exr") + " " + (dir / "b_0000.exr") +
                           " --max-rmse 0.01");
  EXPECT_EQ(r.status, 0) << r.output;
  write_image(dir / "small.exr", ramp(4, 4, 0));
  r = testing::run_shutter("compare " + (dir / "a_0000.exr") + " " + (dir / "small.exr"));
  EXPECT_EQ(r.status, 2) << r.output;
}

}  // namespace
}  // namespace shutter
