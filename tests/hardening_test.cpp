#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/image_metrics.h"
#include "core/error.h"
#include "io/image_file.h"
#include "io/video_reader.h"
#include "objects/scene_loader.h"
#include "test_support.h"

namespace shutter {
namespace {

std::string scene_path() {
  return testing::source_path("scenes/wagon_wheel.toml");
}

// A degenerate up vector passed the loader (0 < 0 is false) and then aborted inside Embree.
TEST(Hardening, AZeroOrVanishingUpVectorIsRefusedByTheLoader) {
  for (const char* up : {"[0, 0, 0]", "[0, 1e-300, 0]", "[0, 0, -2]"}) {
    const std::string text =
        std::string("[camera]\ntype = \"pinhole\"\nup = ") + up + "\n[[fence]]\n";
    try {
      parse_scene(text, "up.toml");
      ADD_FAILURE() << "accepted up = " << up;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("up"), std::string::npos) << e.what();
    }
  }
}

// Values that CLI11 or sscanf wrapped into valid ones without a word.
TEST(Hardening, OutOfRangeSeedsAndResolutionsAreRefused) {
  const testing::TempDir dir;
  const std::string out = " -q -o " + (dir / "x.mkv");
  testing::expect_refused("render " + scene_path() + " --seed=-1" + out, "--seed");
  testing::expect_refused("render " + scene_path() + " --seed 18446744073709551616" + out,
                          "--seed");
  testing::expect_refused("render " + scene_path() + " --resolution 4294967360x36" + out,
                          "--resolution");
  testing::expect_refused("samples --seed=-1 -o " + (dir / "p.csv"), "--seed");
  const auto top =
      testing::run_shutter("render " + scene_path() +
                           " --frames 0 --resolution 32x18 --seed 18446744073709551615" + out);
  EXPECT_EQ(top.status, 0) << top.output;
}

// Two outputs naming one file raced: the frame could be replaced by its map, a video by JSON.
TEST(Hardening, OutputsThatNameTheSameFileAreRefusedBeforeRendering) {
  const testing::TempDir dir;
  testing::expect_refused("render " + scene_path() + " --frames 0 --integrator adaptive -q -o " +
                              (dir / "f_%04d.png") + " --refinement-map " + (dir / "f_%04d.png"),
                          "both name");
  testing::expect_refused("render " + scene_path() + " --frames 0 -q -o " + (dir / "v.mkv") +
                              " --stats " + (dir / "./v.mkv"),
                          "both name");
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// FFV1 cannot slice a frame one pixel wide: an input error, not "internal error".
TEST(Hardening, AFrameTooNarrowForFfv1IsBadInput) {
  const testing::TempDir dir;
  testing::expect_refused(
      "render " + scene_path() + " --frames 0 --resolution 1x18 -q -o " + (dir / "w.mkv"),
      "FFV1 needs at least 2x2");
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// The analysers measured nonsense (0 rev/s off the frame, a crash for a NaN radius, a slope
// from one n) where they should refuse.
TEST(Hardening, AnalysersRefuseRingsWindowsAndRangesThatMeanNothing) {
  const testing::TempDir dir;
  const std::string video = dir / "w.mkv";
  const auto render = testing::run_shutter("render " + scene_path() +
                                           " --frames 0-2 --resolution 64x36 -q -o " + video);
  ASSERT_EQ(render.status, 0) << render.output;
  const std::string wheel = "analyze wheel " + video + " --center 32,18 --spokes 8";
  for (const char* bad : {" --radius nan", " --radius inf", " --radius 1e308",
                          " --radius 10 --inner inf", " --radius 10 --inner 12", " --radius 40"}) {
    testing::expect_refused(wheel + bad, "ring");
  }
  testing::expect_refused("analyze wheel " + video + " --center 500,500 --radius 10", "inside");
  testing::expect_refused(wheel + " --radius 10 --fps -5", "--fps");
  testing::expect_refused(wheel + " --radius 10 --fps nan", "--fps");
  testing::expect_refused("analyze fence " + video + " --window 0,0,60,30 --period nan",
                          "--period");
  testing::expect_refused("convergence --n-min 64 --n-max 16", "--n-max");
  testing::expect_refused("convergence --n-min 16 --n-max 16", "two sample counts");
  EXPECT_EQ(testing::run_shutter(wheel + " --radius 10").status, 0);
}

// Resuming at another resolution mixed two renders' frames in one sequence, exit 0.
TEST(Hardening, ResumeRefusesFramesOfAnotherSize) {
  const testing::TempDir dir;
  const std::string out = " -q -o " + (dir / "f_%04d.exr");
  auto r =
      testing::run_shutter("render " + scene_path() + " --frames 0-1 --resolution 32x18" + out);
  ASSERT_EQ(r.status, 0) << r.output;
  testing::expect_refused(
      "render " + scene_path() + " --frames 0-3 --resolution 64x36 --resume" + out,
      "another render");
  EXPECT_FALSE(std::filesystem::exists(dir / "f_0002.exr"));
  r = testing::run_shutter("render " + scene_path() + " --frames 0-3 --resolution 32x18 --resume" +
                           out);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "f_0003.exr"));
}

// A 61-byte PNG whose header declares 60000x60000 pixels made compare allocate 43 GB and die;
// the declared size is checked first.
TEST(Hardening, AnImageDeclaringAHugeSizeIsRefusedBeforeItIsAllocated) {
  const testing::TempDir dir;
  auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    const std::string body = type + data;
    std::uint32_t crc = 0xffffffffu;  // PNG's CRC-32, bit by bit
    for (unsigned char byte : body) {
      crc ^= byte;
      for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    crc ^= 0xffffffffu;
    return be32(static_cast<std::uint32_t>(data.size())) + body + be32(crc);
  };
  const std::string header = be32(60000) + be32(60000) + std::string("\x08\x02\x00\x00\x00", 5);
  std::ofstream(dir / "huge.png", std::ios::binary)
      << "\x89PNG\r\n\x1a\n" + chunk("IHDR", header) +
             chunk("IDAT", std::string("\x78\x9c\x03\x00", 4)) + chunk("IEND", "");
  testing::expect_refused("compare " + (dir / "huge.png") + " " + (dir / "huge.png"),
                          "declares 60000x60000");
  testing::expect_refused("encode " + (dir / "huge.png") + " -o " + (dir / "v.mkv"),
                          "declares 60000x60000");
}

// A 1000-fps FFV1 video read back with no average rate, so readers took it for 24 fps.
TEST(Hardening, AThousandFramesASecondSurviveTheRoundTrip) {
  const testing::TempDir dir;
  std::ofstream(dir / "fast.toml")
      << "[animation]\nfps = 1000\nframes = 12\n[[wheel]]\nspeed = 3\n";
  const auto r = testing::run_shutter("render " + (dir / "fast.toml") +
                                      " --resolution 32x18 -q -o " + (dir / "fast.mkv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_DOUBLE_EQ(open_video(dir / "fast.mkv")->fps(), 1000.0);
}

// The RMSE of `scene`'s frame 3 at 64x36 rendered with Sobol' 64 spp against the exact
// reference, both rendered by the binary from a scene text.
// Frame 3 of `scene` at 64x36 through a 360° shutter, rendered with `how` (shutter render's
// options) into the folder; the image it wrote.
Image frame_three(const testing::TempDir& dir, const std::string& name, const std::string& scene,
                  const std::string& how) {
  std::ofstream(dir / (name + ".toml")) << scene;
  const auto r = testing::run_shutter("render " + (dir / (name + ".toml")) +
                                      " --frames 3 --resolution 64x36 --shutter-angle 360 -q " +
                                      how + " -o " + (dir / (name + "_%04d.exr")));
  EXPECT_EQ(r.status, 0) << r.output;
  return read_image(dir / (name + "_0003.exr"));
}

constexpr const char* sobol_64 = "--pattern sobol --spp 64";

double sampled_against_exact(const testing::TempDir& dir, const std::string& name,
                             const std::string& scene) {
  return frame_error(frame_three(dir, name + "_s", scene, sobol_64),
                     frame_three(dir, name + "_e", scene, "--integrator exact"))
      .rmse;
}

// Float rays and geometry far from the origin: a wheel a million units out, camera beside it,
// gave RMSE 0.095 against exact (0.003 at the origin), and a wheel a micron across there
// rendered as background. Embree's space is now centred on the camera. The three frames show
// one picture, so the origin's exact frame is the reference of all three (the exact integrator
// itself loses digits on the micron wheel a million units out and slows to a crawl there).
TEST(Hardening, AWheelFarFromTheOriginRendersAsWellAsAtTheOrigin) {
  const testing::TempDir dir;
  auto wheel_at = [](const std::string& centre, double size) {
    auto scaled = [&](double f) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", f * size);
      return std::string(text);
    };
    return "[camera]\ntype = \"orthographic\"\ncenter = " + centre + "\nheight = " + scaled(2.4) +
           "\n[[wheel]]\ncenter = " + centre + "\nradius = " + scaled(1) +
           "\nrim_width = " + scaled(0.08) + "\nhub_radius = " + scaled(0.16) +
           "\nspoke_width = " + scaled(0.06) + "\nspeed = 2.5\n";
  };
  const Image exact = frame_three(dir, "exact", wheel_at("[0, 0]", 1), "--integrator exact");
  const double at_origin =
      frame_error(frame_three(dir, "origin", wheel_at("[0, 0]", 1), sobol_64), exact).rmse;
  EXPECT_LT(at_origin, 0.01);
  EXPECT_LT(frame_error(frame_three(dir, "far", wheel_at("[1e6, 0]", 1), sobol_64), exact).rmse,
            1.5 * at_origin);
  EXPECT_LT(
      frame_error(frame_three(dir, "tiny", wheel_at("[1e6, 1e6]", 1e-6), sobol_64), exact).rmse,
      1.5 * at_origin);
}

// Orthographic rays started at z = 1e4, so a fence beyond it was invisible, and a camera moving
// along its view axis lost the wheel once it had passed it; that motion changes nothing seen.
TEST(Hardening, TheOrthographicCameraSeesEveryZAndIgnoresMotionAlongIt) {
  const testing::TempDir dir;
  EXPECT_LT(sampled_against_exact(dir, "deep",
                                  "[camera]\ntype = \"orthographic\"\nheight = 3\n"
                                  "[[fence]]\norigin = [-3, -1, 20000]\n"),
            0.05);
  const std::string moving =
      "[camera]\ntype = \"orthographic\"\nvelocity = [0, 0, -1e6]\n"
      "[animation]\nframes = 300\n[[wheel]]\nspeed = 1\n";
  const std::string still = "[animation]\nframes = 300\n[[wheel]]\nspeed = 1\n";
  std::ofstream(dir / "moving.toml") << moving;
  std::ofstream(dir / "still.toml") << still;
  for (const char* integrator : {"pattern", "exact"}) {
    for (const char* name : {"moving", "still"}) {
      const auto r =
          testing::run_shutter("render " + (dir / (std::string(name) + ".toml")) +
                               " --frames 250 --resolution 64x36 --integrator " + integrator +
                               " -q -o " + (dir / (std::string(name) + "_%04d.exr")));
      ASSERT_EQ(r.status, 0) << r.output;
    }
    EXPECT_TRUE(read_image(dir / "moving_0250.exr") == read_image(dir / "still_0250.exr"))
        << integrator;
  }
}

// 1024 thin spokes turning ever faster (so not integrated period by period), 1.7 turns an
// exposure: at 640x360 the frame would take hours. It is refused at once, with its estimate.
TEST(Hardening, AnExactFrameOfHoursIsRefusedWithItsEstimate) {
  const testing::TempDir dir;
  std::ofstream(dir / "slow.toml") << "[[wheel]]\nspokes = 1024\nspoke_width = 0.00098\nhub_radius "
                                      "= 0.2\nspeed_ramp = [40, 41]\n";
  testing::expect_refused("render " + (dir / "slow.toml") +
                              " --integrator exact --shutter-angle 360 "
                              "--frames 3 -q -o " +
                              (dir / "slow_%04d.exr"),
                          "frame 3: the exact integrator would compute some");
  EXPECT_FALSE(std::filesystem::exists(dir / "slow_0003.exr"));
}

}  // namespace
}  // namespace shutter
