// Errors a command can know of before it works, reported before it works: each of these was
// once found only after a whole render, or reported unclearly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "io/image_file.h"
#include "objects/scene_loader.h"
#include "test_support.h"

namespace shutter {
namespace {

std::string wheel_scene_path() {
  return testing::source_path("scenes/wagon_wheel.toml");
}

// A bad --stats path, an -o naming a directory and a bench -o in a missing folder failed only
// after the render or the matrix; a full-size render here would take minutes, so exit 2 with
// nothing written shows the check came first.
TEST(EarlyErrors, OutputsThatCannotBeWrittenAreRefusedBeforeAnyWork) {
  const testing::TempDir dir;
  const std::string render = "render " + wheel_scene_path() + " --spp 1024 -q ";
  testing::expect_refused(render + "-o " + (dir / "v.mkv") + " --stats " + (dir / "no/s.json"),
                          "--stats " + (dir / "no/s.json") + ": the folder");
  std::filesystem::create_directory(dir.path() / "folder");
  testing::expect_refused(render + "-o " + (dir / "folder"), "is a directory");
  testing::expect_refused("bench -o " + (dir / "no/b.csv"),
                          "-o " + (dir / "no/b.csv") + ": the folder");
  testing::expect_refused("convergence --csv " + (dir / "no/c.csv"), "--csv");
  testing::expect_refused("samples -o " + (dir / "no/p.png"), "-o");
  std::filesystem::remove(dir.path() / "folder");
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// A wheel ramping to 1000 rev/s outgrows Embree's motion steps part-way: it once stopped at
// that frame, with the frames before it written and no frame named.
TEST(EarlyErrors, AWheelTooFastForEmbreeIsRefusedBeforeTheFirstFrameNamingTheFrame) {
  const testing::TempDir dir;
  std::ofstream(dir / "ramp.toml")
      << "[animation]\nframes = 400\n[[wheel]]\nspeed_ramp = [0, 1000]\n";
  const std::string render = "render " + (dir / "ramp.toml") +
                             " --resolution 32x18 --shutter-angle 360 -q -o " +
                             (dir / "f_%04d.png");
  testing::expect_refused(render, "first at frame 307");
  EXPECT_FALSE(std::filesystem::exists(dir / "f_0000.png"));
  // The frames before it are fine, and the exact integrator has no motion steps to run out of.
  EXPECT_EQ(testing::run_shutter(render + " --frames 300-306").status, 0);
  EXPECT_EQ(testing::run_shutter(render + " --frames 399 --integrator exact").status, 0);
}

// A value just past a limit printed as the limit itself; the object-count error named no key.
TEST(EarlyErrors, SceneErrorsNameTheKeyAndTheValueAsWritten) {
  try {
    parse_scene("[camera]\ntype = \"pinhole\"\nfov = 179.0001\n[[wheel]]\n", "fov.toml");
    ADD_FAILURE() << "fov 179.0001 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.fov: must be between 0.01 and 179 (got 179.0001)"),
              std::string::npos)
        << e.what();
  }
  std::string many;
  for (int i = 0; i < 65; ++i) many += "[[wheel]]\n";
  try {
    parse_scene(many, "many.toml");
    ADD_FAILURE() << "65 objects accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("many.toml:65:1: wheel[64]: one object too many"),
              std::string::npos)
        << e.what();
  }
}

// montage wrote empty columns for --columns beyond its inputs; compare printed half a table
// before a frame-count mismatch; encode's --frames error spoke of a scene it does not have.
TEST(EarlyErrors, CommandsWithoutASceneSayWhatTheyHave) {
  const testing::TempDir dir;
  const std::string render = "render " + wheel_scene_path() + " --resolution 32x18 -q ";
  ASSERT_EQ(testing::run_shutter(render + "--frames 0-1 -o " + (dir / "a_%04d.png")).status, 0);
  ASSERT_EQ(testing::run_shutter(render + "--frames 0 -o " + (dir / "b_%04d.png")).status, 0);

  const auto montage =
      testing::run_shutter("montage " + (dir / "a_%04d.png") + " " + (dir / "a_%04d.png") +
                           " --columns 64 -o " + (dir / "m_%04d.png"));
  ASSERT_EQ(montage.status, 0) << montage.output;
  EXPECT_EQ(read_image_size(dir / "m_0000.png"), read_image_size(dir / "m_0001.png"));
  EXPECT_EQ(read_image_size(dir / "m_0000.png").first, 2 * 32 + 8);  // two panels, one gutter

  const auto compare = testing::expect_refused(
      "compare " + (dir / "a_%04d.png") + " " + (dir / "b_%04d.png"), "ends after 1 frames");
  EXPECT_EQ(compare.output.find("rmse"), std::string::npos) << compare.output;

  const auto encode = testing::expect_refused(
      "encode " + (dir / "a_%04d.png") + " --frames 0-999999999999999999 -o " + (dir / "e.mkv"),
      "a frame pattern has frames");
  EXPECT_EQ(encode.output.find("scene"), std::string::npos) << encode.output;
}

}  // namespace
}  // namespace shutter
