#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/srgb.h"
#include "io/make_sink.h"
#include "io/video_reader.h"
#include "objects/wheel.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

// Renders `frames` frames of a small wheel into `path` and returns them.
std::vector<Image> render_video(const std::string& path, int frames, int width, int height) {
  Scene scene = testing::wheel_scene(0.9, width, height);
  scene.object<Wheel>(0).spoke_color = {0.9f, 0.3f, 0.1f};
  scene.background = {0.1f, 0.2f, 0.6f};
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = "jittered", .dims = 3});
  BoxFilter filter;
  FrameRenderer renderer(geometry, *pattern, filter,
                         {.width = width,
                          .height = height,
                          .samples_per_pixel = 4,
                          .shutter = Shutter::from_angle(180)});
  auto sink = make_sink(path, {.width = width, .height = height, .fps = 24, .crf = 18});
  std::vector<Image> rendered;
  for (int f = 0; f < frames; ++f) {
    rendered.push_back(renderer.render(f));
    sink->write(f, rendered.back());
  }
  sink->finish();
  return rendered;
}

struct Decoded {
  std::vector<DecodedFrame> frames;
  int width, height;
  double fps;
  std::string codec;
};

Decoded decode(const std::string& path) {
  const auto reader = open_video(path);
  Decoded d{{}, reader->width(), reader->height(), reader->fps(), reader->codec_name()};
  while (auto f = reader->next()) d.frames.push_back(std::move(*f));
  return d;
}

// tick: the container's timestamp precision (MP4 keeps the encoder's 1/24 s time base,
// Matroska rounds to milliseconds).
void expect_stream_as_asked(const Decoded& d, int frames, int width, int height, double tick) {
  EXPECT_EQ(static_cast<int>(d.frames.size()), frames);
  EXPECT_EQ(d.width, width);
  EXPECT_EQ(d.height, height);
  EXPECT_NEAR(d.fps, 24.0, 1e-9);
  for (std::size_t i = 0; i < d.frames.size(); ++i) {
    EXPECT_EQ(d.frames[i].image.width, width);
    EXPECT_EQ(d.frames[i].image.height, height);
    EXPECT_NEAR(d.frames[i].seconds - d.frames[0].seconds, i / 24.0, tick) << "frame " << i;
    if (i > 0) {
      EXPECT_GT(d.frames[i].seconds, d.frames[i - 1].seconds);
    }
  }
}

TEST(Video, Mp4DecodesToTheFramesAskedFor) {
  testing::TempDir dir;
  const std::string path = dir / "wheel.mp4";
  const auto rendered = render_video(path, 10, 96, 54);
  const Decoded d = decode(path);
  EXPECT_EQ(d.codec, "h264");
  expect_stream_as_asked(d, 10, 96, 54, 1e-6);
  // Lossy, but close where yuv420p keeps full resolution: the PSNR of BT.709 luma. (Chroma is
  // subsampled 2x2, so saturated edges lose colour detail by design.)
  auto luma = [](const std::uint8_t* p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; };
  for (std::size_t i = 0; i < d.frames.size(); ++i) {
    const Rgb8Image expected = to_srgb8(rendered[i]);
    double squared = 0;
    const std::size_t pixels = expected.pixels.size() / 3;
    for (std::size_t k = 0; k < pixels; ++k) {
      const double e = luma(&expected.pixels[3 * k]) - luma(&d.frames[i].image.pixels[3 * k]);
      squared += e * e;
    }
    const double psnr = 10 * std::log10(255.0 * 255.0 * pixels / squared);
    EXPECT_GT(psnr, 36.0) << "frame " << i;
  }
}

TEST(Video, MkvIsLosslessToTheRenderedEightBitFrames) {
  testing::TempDir dir;
  const std::string path = dir / "wheel.mkv";
  const auto rendered = render_video(path, 6, 50, 31);  // odd sizes are fine for FFV1 RGB
  const Decoded d = decode(path);
  EXPECT_EQ(d.codec, "ffv1");
  expect_stream_as_asked(d, 6, 50, 31, 5e-4);
  for (std::size_t i = 0; i < d.frames.size(); ++i) {
    EXPECT_EQ(d.frames[i].image, to_srgb8(rendered[i])) << "frame " << i;
  }
}

TEST(Video, AnUnfinishedVideoLeavesNoFile) {
  testing::TempDir dir;
  const std::string path = dir / "cut.mkv";
  {
    auto sink = make_sink(path, {.width = 16, .height = 16, .fps = 24});
    sink->write(0, Image(16, 16));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(Video, RenderCommandWritesVideosAndSequencesThatEncodeAssembles) {
  testing::TempDir dir;
  const std::string scene = testing::source_path("scenes/spinning_wheel.toml");
  auto r =
      testing::run_shutter("render " + scene + " --resolution 64x36 --frames 2-6 --spp 2 -q -o " +
                           (dir / "frame_%04d.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_0002.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_0006.png"));
  r = testing::run_shutter("encode '" + (dir / "frame_%04d.png") + "' --fps 24 -o " +
                           (dir / "assembled.mkv"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = testing::run_shutter("render " + scene + " --resolution 64x36 --frames 2-6 --spp 2 -q -o " +
                           (dir / "direct.mkv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const Decoded assembled = decode(dir / "assembled.mkv");
  const Decoded direct = decode(dir / "direct.mkv");
  ASSERT_EQ(assembled.frames.size(), 5u);
  ASSERT_EQ(direct.frames.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(assembled.frames[i].image, direct.frames[i].image);

  std::filesystem::remove(dir / "frame_0004.png");
  r = testing::run_shutter("encode '" + (dir / "frame_%04d.png") + "' -o " + (dir / "gap.mkv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("frame 4 missing"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "gap.mkv"));
}

TEST(Video, H264RefusesOddSizesWithAClearMessage) {
  testing::TempDir dir;
  const auto r =
      testing::run_shutter("render " + testing::source_path("scenes/spinning_wheel.toml") +
                           " --resolution 63x36 --frames 0 -q -o " + (dir / "odd.mp4"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("even width and height"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shutter

namespace shutter {
namespace {

// libav took "file:" and "take:" for protocols: the video went to another name and the
// rename into place failed. A '%' that is no frame number is part of the name.
TEST(Outputs, NamesWithAColonOrAPercentAreWrittenAsGiven) {
  testing::TempDir dir;
  const std::string render = "render " + testing::source_path("scenes/spinning_wheel.toml") +
                             " --resolution 32x18 --frames 0-2 -q -o ";
  for (const char* name : {"file:x.mkv", "take:2.mkv", "100%.mp4"}) {
    const auto r =
        testing::run_shutter(render + "'" + name + "'", "cd '" + dir.path().string() + "' &&");
    EXPECT_EQ(r.status, 0) << name << "\n" << r.output;
    const auto video = open_video((dir.path() / name).string());
    int frames = 0;
    while (video->next()) ++frames;
    EXPECT_EQ(frames, 3) << name;
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 3);
}

// Refused before rendering (io/output_check.h), naming the option and the missing folder.
TEST(Outputs, AnUnwritablePathIsAClearErrorForEveryKind) {
  const std::string scene = testing::source_path("scenes/spinning_wheel.toml");
  for (const char* out : {"/nonexistent/dir/out.mkv", "/nonexistent/dir/out.mp4",
                          "/nonexistent/dir/f_%04d.exr", "/nonexistent/dir/f_%04d.png"}) {
    const auto r = testing::run_shutter("render " + scene + " --resolution 64x36 --frames 0-1 " +
                                        "--spp 1 -q -o '" + out + "'");
    EXPECT_EQ(r.status, 2) << out;
    EXPECT_NE(
        r.output.find(std::string("-o ") + out + ": the folder /nonexistent/dir does not exist"),
        std::string::npos)
        << r.output;
  }
}

// A full disk, simulated by a file size limit (with SIGXFSZ ignored, a write beyond it fails
// with EFBIG as a write to a full disk fails with ENOSPC): every kind of output, the
// statistics included, stops with an error naming the file, and nothing is left behind.
TEST(Outputs, AFullDiskIsAClearErrorAndLeavesNoFile) {
  const std::string scene = testing::source_path("scenes/wagon_wheel.toml");
  for (const char* out : {"out.mkv", "out.mp4", "f_%04d.exr", "f_%04d.png"}) {
    testing::TempDir dir;
    const auto r = testing::run_shutter("render " + scene +
                                            " --resolution 320x180 --frames 0-3 --spp 1 -q -o '" +
                                            (dir / out) + "'",
                                        "trap '' XFSZ; ulimit -f 2;");
    EXPECT_EQ(r.status, 2) << out << ": " << r.output;
    EXPECT_NE(r.output.find("cannot write " + dir.path().string()), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << out;
  }
  testing::TempDir dir;
  const std::string stats = dir / "stats.json";
  const auto r =
      testing::run_shutter("render " + scene + " --resolution 32x18 --frames 0-99 " +
                               "--spp 1 -q --stats " + stats + " -o " + (dir / "f_%04d.png"),
                           "trap '' XFSZ; ulimit -f 8;");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cannot write " + stats), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(stats));
}

// Shards assembled with --frames: a shard missing at either end is named, not silently left
// out; frames outside the range are left out.
TEST(Video, EncodeWithFramesNamesAShardMissingAtEitherEnd) {
  testing::TempDir dir;
  const std::string frames = dir / "f_%04d.png";
  ASSERT_EQ(testing::run_shutter("render " + testing::source_path("scenes/spinning_wheel.toml") +
                                 " --resolution 32x18 --frames 2-5 --spp 1 -q -o " + frames)
                .status,
            0);
  auto r = testing::run_shutter("encode " + frames + " --frames 0-6 -o " + (dir / "a.mkv"));
  EXPECT_EQ(r.status, 2);
  for (const char* missing : {"frame 0 missing", "frame 1 missing", "frame 6 missing"}) {
    EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "a.mkv"));
  r = testing::run_shutter("encode " + frames + " --frames 3-4 -o " + (dir / "b.mkv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(decode(dir / "b.mkv").frames.size(), 2u);
}

TEST(Outputs, AnUnknownOutputKindListsTheKnownOnes) {
  testing::TempDir dir;
  const auto r =
      testing::run_shutter("render " + testing::source_path("scenes/spinning_wheel.toml") +
                           " -q -o " + (dir / "out.avi"));
  EXPECT_EQ(r.status, 2);
  for (const OutputKind& kind : output_kinds()) {
    EXPECT_NE(r.output.find(kind.help), std::string::npos) << kind.name << "\n" << r.output;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace shutter
