#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/make_sink.h"
#include "test_support.h"

namespace shutter {
namespace {

std::string wheel() {
  return testing::source_path("scenes/wagon_wheel.toml");
}

// A directory or an empty file rendered a blank grey video and exited 0.
TEST(FrontDoor, ADirectoryOrAnEmptySceneIsBadInputAndWritesNothing) {
  const testing::TempDir dir;
  const std::filesystem::path root = dir.path();
  std::ofstream(root / "empty.toml").close();
  std::filesystem::create_directory(root / "out");
  for (const auto& [scene, says] :
       {std::pair{testing::source_path("scenes"), std::string("not a scene file")},
        std::pair{(root / "empty.toml").string(), std::string("no objects")}}) {
    const auto r =
        testing::run_shutter("render " + scene + " -q -o " + (root / "out" / "v.mkv").string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(scene), std::string::npos) << r.output;
  }
  EXPECT_TRUE(std::filesystem::is_empty(root / "out"));
}

TEST(FrontDoor, OutputExtensionsAreReadWithoutRegardToCase) {
  const testing::TempDir dir;
  for (const char* name : {"wheel.MP4", "wheel.Mkv", "frame_%04d.EXR", "frame_%04d.PNG"}) {
    const auto r = testing::run_shutter("render " + wheel() +
                                        " --frames 0 --resolution 32x18 -q -o " + (dir / name));
    EXPECT_EQ(r.status, 0) << name << "\n" << r.output;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "wheel.MP4"));
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_0000.EXR"));
}

// The codecs' hundred-odd libraries load only in processes that write or read a video
// (io/video_library.h): a render to EXRs, the usual one, starts without them.
TEST(FrontDoor, OnlyProcessesThatWriteAVideoLoadTheCodecs) {
  const testing::TempDir dir;
  const std::string render = "render " + wheel() + " --frames 0 --resolution 32x18 -q -o ";
  const auto exrs = testing::run_shutter(render + (dir / "frame_%04d.exr"), "LD_DEBUG=files");
  ASSERT_EQ(exrs.status, 0) << exrs.output;
  EXPECT_EQ(exrs.output.find("libavcodec"), std::string::npos);
  const auto video = testing::run_shutter(render + (dir / "wheel.mkv"), "LD_DEBUG=files");
  ASSERT_EQ(video.status, 0) << video.output;
  EXPECT_NE(video.output.find("libavcodec"), std::string::npos);
}

// Identical renders give identical files, of every output kind: no wall-clock time, encoder
// version or random id in them (EXR's DateTime, Matroska's segment id, the muxer's tags).
TEST(FrontDoor, IdenticalRendersWriteByteIdenticalFilesOfEveryKind) {
  const testing::TempDir dir;
  const std::filesystem::path root = dir.path();
  for (const OutputKind& kind : output_kinds()) {
    const std::string name = (kind.sequence ? "frame_%04d" : "video") + kind.name;
    for (const char* run : {"a", "b"}) {
      std::filesystem::create_directories(root / run / kind.name.substr(1));
      const auto r =
          testing::run_shutter("render " + wheel() + " --frames 0-1 --resolution 32x18 -q -o " +
                               (root / run / kind.name.substr(1) / name).string());
      ASSERT_EQ(r.status, 0) << r.output;
    }
    int compared = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(root / "a" / kind.name.substr(1))) {
      const auto twin = root / "b" / kind.name.substr(1) / entry.path().filename();
      EXPECT_EQ(testing::read_file(entry.path()), testing::read_file(twin)) << entry.path();
      ++compared;
    }
    EXPECT_EQ(compared, kind.sequence ? 2 : 1) << kind.name;
  }
}

}  // namespace
}  // namespace shutter
