#include <gtest/gtest.h>

#include <string>

#include "io/image_file.h"
#include "test_support.h"

namespace shutter {
namespace {

// The fence demo had no numbers on screen: the fence readout outlines the analyser's window on
// every panel (dark, then light, so it shows on any picture) and writes what it measures there
// under the panel; a window off the frame or inside out is bad input.
TEST(Montage, TheFenceReadoutOutlinesItsWindowAndWritesItsNumbers) {
  const testing::TempDir dir;
  const std::string video = dir / "fence.mkv";
  ASSERT_EQ(testing::run_shutter("render " + testing::source_path("scenes/picket_fence.toml") +
                                 " --frames 20-23 --resolution 320x180 --spp 1 -q -o " + video)
                .status,
            0);
  auto r = testing::run_shutter("montage " + video + " --fence-window 80,88,160,108 -o " +
                                (dir / "read_%04d.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = testing::run_shutter("montage " + video + " -o " + (dir / "plain_%04d.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  const Image read = read_image(dir / "read_0003.png"), plain = read_image(dir / "plain_0003.png");
  EXPECT_EQ(read.at(78, 86), (Color{0, 0, 0}));
  EXPECT_EQ(read.at(161, 109), (Color{0, 0, 0}));
  EXPECT_GT(read.at(79, 95).r, 0.9f);  // the light line inside the dark one
  EXPECT_EQ(read.at(120, 98), plain.at(120, 98)) << "inside the window nothing is drawn";
  int written = 0;
  for (int y = read.height() - 28; y < read.height(); ++y) {
    for (int x = 0; x < read.width(); ++x) written += read.at(x, y).g > 0.8f;
  }
  EXPECT_GT(written, 50) << "no readout under the panel";
  for (const char* window : {"300,88,400,108", "80,88,60,108"}) {
    r = testing::run_shutter("montage " + video + " --fence-window " + window + " -o " +
                             (dir / "bad.mkv"));
    EXPECT_EQ(r.status, 2) << window << "\n" << r.output;
  }
}

}  // namespace
}  // namespace shutter
