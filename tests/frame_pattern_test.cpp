#include "io/frame_pattern.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace shutter {
namespace {

// Only %d and %0Nd are frame numbers; any other '%' is part of the name. "%004d" is a width of
// 4 (once refused as over 32 for having three digits).
TEST(FramePattern, OnlyDAndZeroPaddedDAreFrameNumbers) {
  EXPECT_FALSE(FramePattern::parse("100%.mp4"));
  EXPECT_FALSE(FramePattern::parse("take:2.mkv"));
  EXPECT_EQ(FramePattern::parse("out/f_%04d.exr")->path(7), "out/f_0007.exr");
  EXPECT_EQ(FramePattern::parse("f_%004d.png")->path(12), "f_0012.png");
  EXPECT_EQ(FramePattern::parse("100%_f_%d.png")->path(3), "100%_f_3.png");
  EXPECT_THROW(FramePattern::parse("f_%33d.png"), InputError);
  EXPECT_THROW(FramePattern::parse("f_%d_%d.png"), InputError);
  EXPECT_THROW(FramePattern::parse("f_%d/x.png"), InputError);
}

}  // namespace
}  // namespace shutter
