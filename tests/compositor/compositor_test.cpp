// shutter's multi-layer EXRs read back as compositors read them (issue 20): by OpenImageIO, the
// library Nuke's and Blender's readers share the format with, and by Blender itself, whose
// compositor pulls a matte out by name and blurs along the vectors. Built apart from
// shutter_tests: linking OpenImageIO costs a process 0.4 s at start (docs/performance.md).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace shutter {
namespace {

struct ExrFile {
  int width = 0, height = 0;
  std::vector<std::string> channels;
  std::vector<float> values;
  std::map<std::string, std::string> attributes;

  float at(const std::string& channel, int x, int y) const {
    const auto it = std::find(channels.begin(), channels.end(), channel);
    EXPECT_NE(it, channels.end()) << channel;
    if (it == channels.end()) return NAN;
    return values[(static_cast<std::size_t>(y) * width + x) * channels.size() +
                  static_cast<std::size_t>(it - channels.begin())];
  }
};

ExrFile read_exr(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
  ExrFile file;
  if (!in) return file;
  const OIIO::ImageSpec& spec = in->spec();
  file.width = spec.width;
  file.height = spec.height;
  file.channels = spec.channelnames;
  file.values.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, file.values.data()));
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    file.attributes[p.name().string()] = p.get_string();
  }
  return file;
}

const std::string wheel = testing::source_path("scenes/wagon_wheel.toml");
constexpr int width = 160, height = 90;

// Frame 40 of the wagon wheel, 2.5 rev/s, at 160x90, through a 180° shutter unless `options`
// give another.
std::string render(const testing::TempDir& dir, const std::string& name,
                   const std::string& options) {
  const std::string shutter =
      options.find("--shutter-angle") == std::string::npos ? " --shutter-angle 180 " : " ";
  const auto r = testing::run_shutter("render " + wheel + " -q --frames 40 --resolution 160x90" +
                                      shutter + options + " -o " + dir / name + "_%04d.exr");
  EXPECT_EQ(r.status, 0) << r.output;
  return dir / (name + "_0040.exr");
}

// The matte of `name` in a file, decoded from its ranks by the id its manifest gives.
std::vector<double> matte_of(const ExrFile& file, const std::string& name) {
  const std::string& manifest = file.attributes.at("cryptomatte/3ae39a5/manifest");
  const std::string hex = nlohmann::json::parse(manifest).at(name);
  const float id = std::bit_cast<float>(static_cast<std::uint32_t>(std::stoul(hex, nullptr, 16)));
  std::vector<double> matte(static_cast<std::size_t>(file.width) * file.height);
  for (int y = 0; y < file.height; ++y) {
    for (int x = 0; x < file.width; ++x) {
      for (const char* layer : {"CryptoObject00", "CryptoObject01", "CryptoObject02"}) {
        const std::string l = layer;
        if (file.at(l + ".r", x, y) == id) matte[y * file.width + x] += file.at(l + ".g", x, y);
        if (file.at(l + ".b", x, y) == id) matte[y * file.width + x] += file.at(l + ".a", x, y);
      }
    }
  }
  return matte;
}

double rmse(const std::vector<double>& a, const std::vector<double>& b) {
  double squares = 0;
  for (std::size_t i = 0; i < a.size(); ++i) squares += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(squares / a.size());
}

TEST(CompositorFiles, OpenImageIOReadsTheLayersAndTheCryptomatteHeader) {
  testing::TempDir dir;
  const ExrFile file =
      read_exr(render(dir, "w", "--spp 16 --passes beauty,vectors,cryptomatte,samples,depth"));
  const std::vector<std::string> expected{
      "R",          "G",          "B",          "CryptoObject00.r", "CryptoObject00.g",
      "CryptoObject00.b", "CryptoObject00.a", "CryptoObject01.r", "CryptoObject01.g",
      "CryptoObject01.b", "CryptoObject01.a", "CryptoObject02.r", "CryptoObject02.g",
      "CryptoObject02.b", "CryptoObject02.a", "Vector.X", "Vector.Y", "Vector.Z", "Vector.W",
      "backward.u", "backward.v", "depth.Z", "forward.u", "forward.v", "samples.count"};
  EXPECT_EQ(file.channels, expected);
  // The key is the first seven hex digits of MurmurHash3_32("CryptoObject").
  EXPECT_EQ(file.attributes.at("cryptomatte/3ae39a5/name"), "CryptoObject");
  EXPECT_EQ(file.attributes.at("cryptomatte/3ae39a5/hash"), "MurmurHash3_32");
  EXPECT_EQ(file.attributes.at("cryptomatte/3ae39a5/conversion"), "uint32_to_float32");
  const auto manifest = nlohmann::json::parse(file.attributes.at("cryptomatte/3ae39a5/manifest"));
  EXPECT_EQ(manifest.size(), 3u);
  for (const char* part : {"wheel0/hub", "wheel0/spokes", "wheel0/rim"}) {
    EXPECT_TRUE(manifest.contains(part)) << part;
  }
  // Every id in the pixels is a manifest entry's; every pixel took 16 samples.
  std::set<std::string> seen;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      EXPECT_EQ(file.at("samples.count", x, y), 16.0f);
      const float id = file.at("CryptoObject00.r", x, y);
      if (id == 0) continue;
      char hex[9];
      std::snprintf(hex, sizeof hex, "%08x", std::bit_cast<std::uint32_t>(id));
      seen.insert(hex);
    }
  }
  std::set<std::string> listed;
  for (const auto& [name, hex] : manifest.items()) listed.insert(hex);
  EXPECT_EQ(seen, listed);
  // Blender's Vector pass is the forward and backward layers rearranged.
  EXPECT_EQ(file.at("Vector.X", 80, 20), file.at("backward.u", 80, 20));
  EXPECT_EQ(file.at("Vector.W", 80, 20), -file.at("forward.v", 80, 20));
  EXPECT_NE(file.at("forward.u", 80, 20), 0.0f);
}

// The passes cost the beauty nothing: it is bit-identical to a render without them.
TEST(CompositorFiles, TheBeautyIsTheSameWithOrWithoutPasses) {
  testing::TempDir dir;
  const ExrFile with = read_exr(render(dir, "with", "--spp 16 --passes vectors,cryptomatte"));
  const ExrFile without = read_exr(render(dir, "without", "--spp 16"));
  ASSERT_EQ(without.channels, (std::vector<std::string>{"R", "G", "B"}));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (const char* c : {"R", "G", "B"}) ASSERT_EQ(with.at(c, x, y), without.at(c, x, y));
    }
  }
}

bool have_blender() { return testing::run_command("command -v blender").status == 0; }

// Blender's compositor on a shutter file: tests/blender/composite_passes.py. Blender 3.4.1
// itself now and then dies of a segmentation fault while compositing (once in a CI run, with
// an empty backtrace, in its Vector Blur node, on a file that it composited in every other
// run): a run killed by a signal is tried again, three runs in all, and any other failure
// fails at once.
void composite_in_blender(const std::string& file, const testing::TempDir& out) {
  const std::string command = "blender -b --factory-startup --python " +
                              testing::source_path("tests/blender/composite_passes.py") + " -- " +
                              file + " " + std::to_string(width) + " " +
                              std::to_string(height) + " wheel0/spokes " + out.path().string();
  testing::CommandResult r;
  for (int run = 0; run < 3 && (run == 0 || r.status > 128); ++run) {
    r = testing::run_command(command);
  }
  ASSERT_EQ(r.status, 0) << r.output;
}

std::vector<double> red_of(const ExrFile& file) {
  std::vector<double> red(static_cast<std::size_t>(file.width) * file.height);
  for (int y = 0; y < file.height; ++y) {
    for (int x = 0; x < file.width; ++x) red[y * file.width + x] = file.at("R", x, y);
  }
  return red;
}

// Blender's Cryptomatte node, given the name wheel0/spokes, pulls out of a motion-blurred
// frame the matte of the spokes: the exact integrator's, to float precision, from its own file,
// and within 1e-3 of it from 4096 Sobol' samples a pixel.
TEST(Blender, CryptomatteNodeExtractsTheExactSpokeMatteByName) {
  if (!have_blender()) GTEST_SKIP() << "blender is not installed (scripts/deps.sh installs it)";
  testing::TempDir dir, exact_out, sampled_out;
  const ExrFile exact_file = read_exr(render(dir, "exact", "--integrator exact --passes cryptomatte"));
  const std::vector<double> exact = matte_of(exact_file, "wheel0/spokes");
  double spoke_pixels = 0;
  for (double c : exact) spoke_pixels += c > 0;
  EXPECT_GT(spoke_pixels, 1000);
  composite_in_blender(dir / "exact_0040.exr", exact_out);
  EXPECT_LT(rmse(red_of(read_exr(exact_out / "matte.exr")), exact), 1e-6);
  composite_in_blender(render(dir, "sampled", "--pattern sobol --spp 4096 --passes cryptomatte"),
                       sampled_out);
  const double error = rmse(red_of(read_exr(sampled_out / "matte.exr")), exact);
  EXPECT_LT(error, 1e-3);
  std::printf("Blender's spoke matte against the exact coverage: RMSE %.2e (4096 Sobol' spp)\n",
              error);
}

// The share of the circle of `radius` pixels about the film's centre, where the wheel is,
// that a frame shows as sky.
double sky_around(const ExrFile& f, double radius, double sky) {
  constexpr int steps = 720;
  int count = 0;
  for (int k = 0; k < steps; ++k) {
    const double a = 2 * std::numbers::pi * k / steps;
    count += std::abs(f.at("R", static_cast<int>(80 + radius * std::cos(a)),
                           static_cast<int>(45 - radius * std::sin(a))) -
                      sky) < 0.01;
  }
  return static_cast<double>(count) / steps;
}

// Blender's Vector Blur node, given the vectors and depth of an instantaneous frame, smears
// the spokes along their circles, over the sky between them, and leaves the sky beyond the
// rim. The same frame with its vectors turned a quarter turn, radial, is the control: the
// spokes smear along themselves and the rim across the sky beyond it.
TEST(Blender, VectorBlurNodeBlursTheSpokesAlongTheirCircles) {
  if (!have_blender()) GTEST_SKIP() << "blender is not installed (scripts/deps.sh installs it)";
  testing::TempDir dir, out, control_out;
  const std::string sharp_path =
      render(dir, "sharp", "--shutter-angle 0 --spp 16 --passes vectors,depth");
  // (x, y) turned a quarter turn clockwise is (y, -x), with OpenImageIO's own tool.
  const auto turned = testing::run_command(
      "oiiotool " + sharp_path + " --ch R,G,B,Vector.Y,Vector.X,Vector.W,Vector.Z,depth.Z " +
      "--mulc 1,1,1,1,-1,1,-1,1 --chnames R,G,B,Vector.X,Vector.Y,Vector.Z,Vector.W,depth.Z -o " +
      dir / "radial.exr");
  ASSERT_EQ(turned.status, 0) << turned.output;
  composite_in_blender(sharp_path, out);
  composite_in_blender(dir / "radial.exr", control_out);
  const ExrFile sharp = read_exr(sharp_path), blurred = read_exr(out / "vector_blur.exr"),
                control = read_exr(control_out / "vector_blur.exr");
  const double sky = sharp.at("R", 0, 0);
  // The wheel: 37.5 px in radius, a hub of 5.6 px, a rim 3 px wide.
  const double spokes = 20, beyond = 42;
  const double sharp_gaps = sky_around(sharp, spokes, sky), gaps = sky_around(blurred, spokes, sky),
               control_gaps = sky_around(control, spokes, sky);
  std::printf("sky around the spokes: %.2f sharp, %.2f blurred, %.2f radial; beyond the rim: "
              "%.2f, %.2f, %.2f\n",
              sharp_gaps, gaps, control_gaps, sky_around(sharp, beyond, sky),
              sky_around(blurred, beyond, sky), sky_around(control, beyond, sky));
  EXPECT_LT(gaps, sharp_gaps - 0.2);
  EXPECT_LT(gaps, control_gaps - 0.1);
  EXPECT_GT(sky_around(blurred, beyond, sky), 0.95);
  EXPECT_LT(sky_around(control, beyond, sky), 0.5);
}

// Cycles renders `shutter export --to blender`'s script of a scene as shutter's exact
// reference renders the scene, to within its own noise and floor (docs/cycles.md).
double cycles_against_exact(const std::string& scene_name, const std::string& frame,
                            const std::string& angle, const std::string& resolution, int spp) {
  testing::TempDir dir;
  const std::string scene = testing::source_path("scenes/" + scene_name + ".toml");
  const auto exported = testing::run_shutter("export --to blender " + scene +
                                             " --shutter-angle " + angle + " -o " + dir / "s.py");
  EXPECT_EQ(exported.status, 0) << exported.output;
  const auto cycles = testing::run_command(
      "blender -b --factory-startup --python " + dir / "s.py" + " -- --output " +
      dir / "cycles_%04d.exr" + " --frames " + frame + " --resolution " + resolution +
      " --spp " + std::to_string(spp));
  EXPECT_EQ(cycles.status, 0) << cycles.output;
  const auto exact = testing::run_shutter("render " + scene + " -q --integrator exact --frames " +
                                          frame + " --resolution " + resolution +
                                          " --shutter-angle " + angle + " -o " +
                                          dir / "exact_%04d.exr");
  EXPECT_EQ(exact.status, 0) << exact.output;
  const std::string number = std::string(4 - frame.size(), '0') + frame;
  const ExrFile a = read_exr(dir / ("cycles_" + number + ".exr")),
                b = read_exr(dir / ("exact_" + number + ".exr"));
  std::vector<double> red_a, red_b;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      red_a.push_back(a.at("R", x, y));
      red_b.push_back(b.at("R", x, y));
    }
  }
  return rmse(red_a, red_b);
}

TEST(Blender, CyclesRendersTheExportedWheelAndFenceAsTheExactReference) {
  if (!have_blender()) GTEST_SKIP() << "blender is not installed (scripts/deps.sh installs it)";
  // The benchmark wheel turning 40° through a 360° shutter (orthographic, 1024 spp), and the
  // picket fence sliding through a 180° one (pinhole, 512 spp).
  const double wheel = cycles_against_exact("benchmark_wheel", "0", "360", "160x120", 1024);
  const double fence = cycles_against_exact("picket_fence", "20", "180", "160x90", 512);
  std::printf("Cycles against the exact reference: wheel %.2e, fence %.2e\n", wheel, fence);
  EXPECT_LT(wheel, 4e-3);
  EXPECT_LT(fence, 8e-3);
}

}  // namespace
}  // namespace shutter
