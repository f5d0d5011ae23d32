#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "core/srgb.h"
#include "io/background_sink.h"
#include "io/make_sink.h"
#include "io/video_reader.h"
#include "test_support.h"

namespace shutter {
namespace {

// A frame unlike its neighbours: a ramp that moves with the frame number.
Image numbered_frame(int frame, int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float v = static_cast<float>((x + 3 * y + 7 * frame) % 64) / 63.0f;
      image.at(x, y) = {v, 1.0f - v, 0.5f * v};
    }
  }
  return image;
}

// Records what reaches it, and fails on one frame.
class RecordingSink final : public FrameSink {
 public:
  RecordingSink(std::vector<std::int64_t>& written, std::int64_t failing)
      : written_(written), failing_(failing) {}
  void write(std::int64_t frame, const Image&) override {
    if (frame == failing_) throw std::runtime_error("frame " + std::to_string(frame) + " failed");
    written_.push_back(frame);
  }
  void finish() override { written_.push_back(-1); }

 private:
  std::vector<std::int64_t>& written_;
  std::int64_t failing_;
};

TEST(BackgroundSink, EveryFrameArrivesInOrderAndLosslessly) {
  testing::TempDir dir;
  const std::string path = dir / "frames.mkv";
  std::vector<Image> frames;
  {
    BackgroundSink sink(make_sink(path, {.width = 40, .height = 24, .fps = 24}));
    for (int f = 0; f < 12; ++f) {
      frames.push_back(numbered_frame(f, 40, 24));
      if (f % 2) {
        sink.take(f, numbered_frame(f, 40, 24));  // handed over, not copied
      } else {
        sink.write(f, frames.back());
      }
    }
    sink.finish();
  }
  const auto reader = open_video(path);
  std::size_t decoded = 0;
  while (auto f = reader->next()) {
    ASSERT_LT(decoded, frames.size());
    EXPECT_EQ(f->image, to_srgb8(frames[decoded])) << "frame " << decoded;
    ++decoded;
  }
  EXPECT_EQ(decoded, frames.size());
}

TEST(BackgroundSink, AnErrorOfTheInnerSinkIsThrownByALaterCall) {
  std::vector<std::int64_t> written;
  BackgroundSink sink(std::make_unique<RecordingSink>(written, 2));
  std::string message;
  try {
    for (int f = 0; f < 6; ++f) sink.write(f, Image(4, 4));
    sink.finish();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_EQ(message, "frame 2 failed");
  ASSERT_GE(written.size(), 2u);
  EXPECT_EQ(written[0], 0);
  EXPECT_EQ(written[1], 1);
  EXPECT_EQ(std::count(written.begin(), written.end(), -1), 0) << "finished despite the error";
}

TEST(BackgroundSink, DestroyedUnfinishedItLeavesNoFile) {
  testing::TempDir dir;
  {
    BackgroundSink sink(make_sink(dir / "cut.mkv", {.width = 16, .height = 16, .fps = 24}));
    sink.write(0, Image(16, 16));
    sink.write(1, Image(16, 16));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace shutter
