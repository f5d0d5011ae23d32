#include <gtest/gtest.h>

#include <cmath>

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
