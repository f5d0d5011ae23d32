// `shutter bench --passes`: what the compositing passes cost beside the beauty, in rendering
// and in encoding the frame's EXR, and what they hold in memory.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <sstream>

#include "app/bench_modes.h"
#include "app/bench_support.h"
#include "io/compositing_layers.h"
#include "io/exr_encoding.h"
#include "io/whole_file.h"
#include "objects/scene_loader.h"

namespace shutter {

namespace {

constexpr int passes_timed_frames = 24, passes_timed_passes = 5;

struct PassChoice {
  const char* label;
  PassSet passes;
};

// The fastest of five encodings of the frame's EXR, in seconds, and its size in bytes.
std::pair<double, std::size_t> encoding(const RenderedFrame& frame) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t bytes = 0;
  for (int i = 0; i < 5; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const std::string encoded = encode_exr(compositing_layers(frame));
    best = std::min(
        best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    bytes = encoded.size();
  }
  return {best, bytes};
}

std::size_t bytes_per_pixel(const RenderedFrame& frame) {
  const FramePasses& p = frame.passes;
  const std::size_t pixels = static_cast<std::size_t>(frame.beauty.width()) * frame.beauty.height();
  return (pixels * sizeof(Color) + p.vectors.size() * sizeof(MotionVector) +
          p.mattes.size() * sizeof(MatteRanks) +
          (p.samples.size() + p.depth.size()) * sizeof(float)) /
         pixels;
}

}  // namespace

void run_passes_bench(const BenchOptions& o) {
  const char* scenes[] = {"wagon_wheel", "picket_fence", "checkerboard"};
  const PassChoice choices[] = {
      {"beauty", {}},
      {"vectors,cryptomatte", {.vectors = true, .cryptomatte = true}},
      {"all", {.vectors = true, .cryptomatte = true, .samples = true, .depth = true}}};
  std::ostringstream out;
  out << "# shutter bench --passes: 320x180, 180-degree box shutter, Sobol' shaped to motion; "
         "render seconds a frame over frames 0-23 (the fastest of five passes, the pass sets' "
         "in turn), the EXR's encoding in memory (the fastest of five, frame 12), and the frame's "
         "bytes a pixel in memory\n\n"
         "| scene | spp | passes | render s/frame | against beauty | encode s | EXR bytes | "
         "bytes/pixel |\n|---|---|---|---|---|---|---|---|\n";
  for (const char* name : scenes) {
    Scene scene = load_scene(o.scenes_dir + "/" + name + ".toml");
    EmbreeDevice device;
    const SceneGeometry geometry(device, scene);
    for (const int spp : {16, 64}) {
      BenchMethod method;
      method.pattern = {.name = "sobol", .dims = 3, .space_time = SpaceTime::Motion};
      method.spp = method.parameter = spp;
      std::vector<BenchIntegrator> integrators;
      std::vector<const FrameIntegrator*> timed;
      for (const PassChoice& choice : choices) {
        BenchScene bench{.name = name, .scene = scene, .frames = {12}};
        bench.settings = {.width = 320, .height = 180, .seed = o.seed, .shutter = Shutter(0, 0.5)};
        bench.settings.passes = choice.passes;
        integrators.push_back(make_bench_integrator(method, bench, geometry));
        timed.push_back(integrators.back().integrator.get());
      }
      const std::vector<double> seconds =
          interleaved_seconds_per_frame(timed, passes_timed_frames, passes_timed_passes);
      for (std::size_t i = 0; i < std::size(choices); ++i) {
        const RenderedFrame frame = timed[i]->render_frame(12);
        const auto [encode_seconds, bytes] = encoding(frame);
        char line[256];
        std::snprintf(line, sizeof line, "| %s | %d | %s | %.4f | %.3fx | %.4f | %zu | %zu |\n",
                      name, spp, choices[i].label, seconds[i], seconds[i] / seconds[0],
                      encode_seconds, bytes, bytes_per_pixel(frame));
        out << line;
        if (!o.quiet) std::fputs(line, stderr);
      }
    }
  }
  std::fputs(out.str().c_str(), stdout);
  write_whole_file(o.output, out.str());
}

}  // namespace shutter
