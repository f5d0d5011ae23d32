#include <gtest/gtest.h>

#include <filesystem>

#include "objects/wheel.h"
#include "core/error.h"
#include "objects/scene_loader.h"
#include "test_support.h"

namespace shutter {
namespace {

using testing::source_path;

// The message of the InputError that parsing `text` throws, or "" if it parses.
std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneLoader, EveryShippedSceneLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("scenes"))) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene scene = load_scene(entry.path());
    EXPECT_GT(scene.objects.size(), 0u);
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(SceneLoader, ReadsTheWagonWheelRamp) {
  const Scene scene = load_scene(source_path("scenes/wagon_wheel.toml"));
  ASSERT_EQ(scene.all<Wheel>().size(), 1u);
  const Wheel& w = scene.object<Wheel>(0);
  EXPECT_EQ(w.spokes, 8);
  EXPECT_DOUBLE_EQ(w.speed_start, 0.0);
  EXPECT_DOUBLE_EQ(w.speed_end, 7.5);
  EXPECT_DOUBLE_EQ(scene.duration(), 5.0);
  EXPECT_EQ(scene.animation.frames, 120);
}

TEST(SceneLoader, MalformedFileNamesLineAndColumn) {
  const std::string e = error_of("[camera]\nresolution = [640, 360\n");
  EXPECT_NE(e.find("bad.toml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("syntax error"), std::string::npos) << e;
}

TEST(SceneLoader, WrongTypeNamesLineAndKey) {
  const std::string e = error_of("[animation]\nfps = 24\nframes = \"many\"\n");
  EXPECT_NE(e.find("bad.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("animation.frames"), std::string::npos) << e;
  EXPECT_NE(e.find("expected an integer"), std::string::npos) << e;
}

TEST(SceneLoader, UnknownKeyNamesLineAndKey) {
  const std::string e = error_of("[[wheel]]\nradius = 1.0\nspokez = 8\n");
  EXPECT_NE(e.find("bad.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("wheel[0].spokez: unknown key; did you mean spokes?"), std::string::npos) << e;
  // A key near no valid one gets no guess.
  const std::string far = error_of("[[wheel]]\nflange = 8\n");
  EXPECT_NE(far.find("wheel[0].flange: unknown key"), std::string::npos) << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

// Every option family's unknown name gets the nearest valid one, and the list.
TEST(NamedTables, AnUnknownNameSuggestsTheNearestAndListsTheChoices) {
  const auto r = testing::run_shutter("render " + source_path("scenes/wagon_wheel.toml") +
                                      " --criteria contrst -o x.mkv");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--criteria contrst: unknown; did you mean contrast? The choices: "
                          "contrast, variance, object, signature, trace-hash"),
            std::string::npos)
      << r.output;
}

TEST(SceneLoader, OutOfRangeValueNamesLineAndKey) {
  const std::string e = error_of("[[wheel]]\nspokes = 0\n");
  EXPECT_NE(e.find("bad.toml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("wheel[0].spokes: must be between 1 and 1024 (got 0)"), std::string::npos)
      << e;
}

TEST(SceneLoader, RejectsNonFiniteAndAbsurdNumbers) {
  EXPECT_NE(error_of("[animation]\nfps = nan\n").find("animation.fps: must be a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("[animation]\nfps = inf\n").find("animation.fps"), std::string::npos);
  EXPECT_NE(error_of("[camera]\nresolution = [100000, 10]\n").find("camera.resolution"),
            std::string::npos);
  EXPECT_NE(error_of("[[wheel]]\nspeed = 1e9\n").find("wheel[0].speed"), std::string::npos);
}

TEST(SceneLoader, RejectsOverlappingParts) {
  EXPECT_NE(error_of("[[wheel]]\nspokes = 64\nspoke_width = 0.1\n")
                .find("wheel[0].spoke_width: is too wide"),
            std::string::npos);
  EXPECT_NE(error_of("[[fence]]\npicket_width = 0.3\nspacing = 0.2\n").find("fence[0].spacing"),
            std::string::npos);
}

TEST(SceneLoader, MissingFileIsAnInputError) {
  EXPECT_THROW(load_scene("/nonexistent/scene.toml"), InputError);
}

TEST(SceneLoader, CommandLineExitsNonZeroWithTheLocation) {
  testing::TempDir dir;
  const std::string scene = dir / "bad.toml";
  FILE* f = std::fopen(scene.c_str(), "w");
  std::fputs("[animation]\nframes = -3\n", f);
  std::fclose(f);
  const auto result = testing::run_shutter("render " + scene + " -o " + (dir / "out.mkv"));
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find("bad.toml:2:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("animation.frames"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.mkv"));
}

}  // namespace
}  // namespace shutter
