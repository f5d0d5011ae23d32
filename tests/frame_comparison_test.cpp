#include "frame_comparison.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shutter {
namespace {

// Known differences: one pixel off by 0.5 in one channel, one by 0.05 in all three.
TEST(FrameComparison, MeasuresKnownDifferences) {
  Image golden(4, 5), frame(4, 5);
  frame.at(2, 3).g = 0.5f;
  frame.at(1, 0) = {0.05f, 0.05f, 0.05f};
  const auto c = testing::compare_frames(frame, golden, 0.1);
  EXPECT_NEAR(c.rmse, std::sqrt((0.25 + 3 * 0.0025) / (3 * 20)), 1e-7);
  EXPECT_DOUBLE_EQ(c.failing_fraction, 1.0 / 20);
  EXPECT_NEAR(c.max_error, 0.5, 1e-7);
  EXPECT_EQ(c.max_x, 2);
  EXPECT_EQ(c.max_y, 3);
  EXPECT_EQ(testing::compare_frames(golden, golden, 0.1).rmse, 0);
}

}  // namespace
}  // namespace shutter
