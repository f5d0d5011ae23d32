// `shutter export --to blender` (issue 21): the script describes the scene as shutter models
// it, and what Cycles cannot be given the same way is refused with the reason. That Cycles
// renders it as the exact reference is tests/compositor/'s (Blender.*).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/blender_export.h"
#include "filter/shutter.h"
#include "objects/scene_loader.h"
#include "test_support.h"

namespace shutter {
namespace {

// The SCENE the script holds, as JSON.
nlohmann::json described(const std::string& script) {
  const std::string open = "json.loads(r\"\"\"", close = "\"\"\")";
  const auto from = script.find(open) + open.size();
  return nlohmann::json::parse(script.substr(from, script.find(close, from) - from));
}

TEST(BlenderExport, DescribesTheWheelCameraAndShutterAsShutterModelsThem) {
  const Scene scene = load_scene(testing::source_path("scenes/wagon_wheel.toml"));
  const nlohmann::json s = described(blender_scene_script(scene, Shutter::from_angle(180)));
  EXPECT_EQ(s["shutter"], 0.5);
  EXPECT_EQ(s["frames"], 120);
  EXPECT_EQ(s["camera"]["type"], "orthographic");
  EXPECT_EQ(s["camera"]["height"], 2.4);
  const auto& wheel = s["objects"].at(0);
  EXPECT_EQ(wheel["kind"], "wheel");
  EXPECT_EQ(wheel["label"], "wheel0");
  EXPECT_EQ(wheel["spokes"], 8);
  EXPECT_EQ(wheel["speed_start"], 0.0);
  EXPECT_DOUBLE_EQ(wheel["acceleration"].get<double>(), 7.5 / 5);  // rev/s², over 120 frames
}

TEST(BlenderExport, DescribesTheFenceAndThePinhole) {
  const Scene scene = load_scene(testing::source_path("scenes/picket_fence.toml"));
  const nlohmann::json s = described(blender_scene_script(scene, Shutter::from_angle(0)));
  EXPECT_EQ(s["shutter"], 0.0);
  EXPECT_EQ(s["camera"]["type"], "pinhole");
  EXPECT_EQ(s["camera"]["fov"], 50.0);
  EXPECT_EQ(s["objects"].at(0)["pickets"], 1200);
  EXPECT_EQ(s["objects"].at(0)["direction"], (nlohmann::json{-1.0, 0.0, 0.0}));
}

TEST(BlenderExport, RefusesWhatCyclesCannotBeGivenTheSameWay) {
  auto refusal = [](const Scene& scene, const Shutter& shutter) {
    try {
      blender_scene_script(scene, shutter);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const Scene board = load_scene(testing::source_path("scenes/checkerboard.toml"));
  EXPECT_NE(refusal(board, Shutter::from_angle(0)).find("checkerboard[0] is a checkerboard"),
            std::string::npos);
  const Scene propeller = load_scene(testing::source_path("scenes/propeller.toml"));
  EXPECT_NE(refusal(propeller, Shutter::from_angle(0)).find("rolling shutter"), std::string::npos);
  const Scene wheel = load_scene(testing::source_path("scenes/wagon_wheel.toml"));
  EXPECT_NE(refusal(wheel, Shutter(0, 0.5, ShutterShape::Tent)).find("box shutter"),
            std::string::npos);
  EXPECT_NE(refusal(wheel, Shutter(-0.25, 0.25)).find("opens at"), std::string::npos);
  testing::TempDir dir;
  testing::expect_refused("export --to blender " +
                              testing::source_path("scenes/checkerboard.toml") + " -o " +
                              dir / "board.py",
                          "not exported");
  EXPECT_FALSE(std::filesystem::exists(dir / "board.py"));
}

}  // namespace
}  // namespace shutter
