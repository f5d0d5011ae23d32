// The propeller of issue 19: a rimless wheel whose straight blades a rolling shutter bends,
// measured against the closed-form prediction of analysis/blade_analyser.h.
#include <gtest/gtest.h>

#include "analysis/blade_analyser.h"
#include "core/error.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"
#include "test_support.h"

namespace shutter {
namespace {

Image propeller_frame(const Scene& scene, std::int64_t frame) {
  return testing::sobol_frame(scene, Shutter::from_angle(scene.animation.shutter_angle), frame, 16);
}

Scene small_propeller() {
  Scene scene = load_scene(testing::source_path("scenes/propeller.toml"));
  scene.camera.width = 320;
  scene.camera.height = 180;
  return scene;
}

// On instantaneous rolling renders, the blades' coverage centroid in each clean row lies within
// half a pixel of the predicted crossing; against a global render the same prediction is off
// by pixels, so the measurement can tell the two apart.
TEST(Propeller, TheBladesCurveMatchesTheRollingShutterPrediction) {
  const Scene scene = small_propeller();
  const Shutter instant = Shutter::from_angle(0);
  for (const std::int64_t frame : {0, 7, 23}) {
    const BladeAnalysis a = analyse_blades(propeller_frame(scene, frame), frame, scene, 0, instant);
    EXPECT_GT(a.crossings.size(), 60u) << frame;
    EXPECT_LT(a.max_deviation, 0.5) << frame;
  }
  Scene global = scene;
  global.camera.readout = {};
  const BladeAnalysis wrong = analyse_blades(propeller_frame(global, 7), 7, scene, 0, instant);
  EXPECT_GT(wrong.max_deviation, 5.0);
  const BladeAnalysis right = analyse_blades(propeller_frame(global, 7), 7, global, 0, instant);
  EXPECT_LT(right.max_deviation, 0.5);
}

TEST(Propeller, ARimlessWheelNeedsAHubOnlyWhereItsBladesWouldMeet) {
  const std::string two_blades =
      "[[wheel]]\nrim_width = 0\nhub_radius = 0\nspokes = 2\n"
      "spoke_width = 0.3\n";
  const Scene scene = parse_scene(two_blades, "two.toml");
  EXPECT_EQ(scene.object<Wheel>(0).rim_width, 0);
  try {
    parse_scene("[[wheel]]\nrim_width = 0\nhub_radius = 0\nspokes = 3\nspoke_width = 0.2\n",
                "three.toml");
    ADD_FAILURE() << "three blades meeting at the centre were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("three.toml:5:15: wheel[0].spoke_width: is too wide"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("a hub_radius over 0.057735"), std::string::npos)
        << e.what();
  }
}

// A wheel the scene does not have was an internal error (exit 1) from the vector's range check.
TEST(Propeller, AnalyseRefusesAWheelTheSceneDoesNotHave) {
  testing::expect_refused("analyze propeller no-such-video.mkv --scene " +
                              testing::source_path("scenes/propeller.toml") + " --wheel 3",
                          "propeller.toml: has no wheel[3]");
}

TEST(Propeller, AnalyseRefusesAColumnReadout) {
  Scene scene = small_propeller();
  scene.camera.readout = {.order = "left-to-right", .skew = 0.5};
  EXPECT_THROW(analyse_blades(Image(320, 180), 0, scene, 0, Shutter::from_angle(0)), InputError);
}

}  // namespace
}  // namespace shutter
