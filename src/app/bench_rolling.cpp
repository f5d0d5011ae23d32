// `shutter bench --rolling`: what a rolling shutter costs at equal samples, and the accuracy
// each readout reaches against its own exact reference.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>

#include "app/bench_modes.h"
#include "app/bench_support.h"
#include "io/whole_file.h"
#include "objects/scene_loader.h"

namespace shutter {

namespace {

constexpr int readout_timed_frames = 24, readout_timed_passes = 3;

// One readout of a scene, ready to render: its reference frames and its Embree geometry.
struct ReadoutRun {
  Readout readout;
  BenchScene bench;
  EmbreeDevice device;
  SceneGeometry geometry;
  ReadoutRun(const Readout& r, BenchScene b)
      : readout(r), bench(std::move(b)), geometry(device, bench.scene) {}
};

BenchMethod sobol(int spp) {
  BenchMethod method;
  method.label = "sobol";
  method.pattern = {.name = "sobol", .dims = 3, .space_time = SpaceTime::Motion};
  method.spp = method.parameter = spp;
  return method;
}

// Seconds a frame of each readout over frames 0 to readout_timed_frames − 1: over a second of the
// animation, not just the two frames the errors are measured on, since a rolling shutter
// changes the picture, and what a frame costs depends on what it shows.
std::vector<double> seconds_per_frame(const BenchMethod& method,
                                      const std::vector<std::unique_ptr<ReadoutRun>>& runs) {
  std::vector<BenchIntegrator> integrators;
  std::vector<const FrameIntegrator*> timed;
  for (const auto& run : runs) {
    integrators.push_back(make_bench_integrator(method, run->bench, run->geometry));
    timed.push_back(integrators.back().integrator.get());
  }
  return interleaved_seconds_per_frame(timed, readout_timed_frames, readout_timed_passes);
}

}  // namespace

void run_rolling_bench(const BenchOptions& o) {
  const std::pair<const char*, std::vector<std::int64_t>> scenes[] = {
      {"propeller", {10, 11}}, {"wagon_wheel", {40, 41}}, {"picket_fence", {20, 21}}};
  const Readout readouts[] = {
      {}, {.order = "top-to-bottom", .skew = 0.75}, {.order = "left-to-right", .skew = 0.75}};
  const RenderSettings settings{
      .width = 320, .height = 180, .seed = o.seed, .shutter = Shutter(0, 0.5)};
  std::ostringstream out;
  out << "# shutter bench --rolling: 320x180, 180-degree box shutter, Sobol' shaped to motion; "
         "seconds a frame over frames 0-23 (the fastest of three passes, the readouts' in turn), "
         "RMSE over two frames against the exact reference of the same readout\n\n"
         "| scene | readout | spp | s/frame | against global | RMSE |\n|---|---|---|---|---|---|\n";
  for (const auto& [name, frames] : scenes) {
    std::vector<std::unique_ptr<ReadoutRun>> runs;
    for (const Readout& readout : readouts) {
      Scene scene = load_scene(o.scenes_dir + "/" + name + ".toml");
      scene.camera.readout = readout;
      runs.push_back(std::make_unique<ReadoutRun>(
          readout, bench_scene(std::move(scene), name, frames, settings, o.cache)));
    }
    for (const int spp : {16, 64}) {
      const BenchMethod method = sobol(spp);
      const std::vector<double> seconds = seconds_per_frame(method, runs);
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const BenchResult r = run_bench_method(method, runs[i]->bench, runs[i]->geometry);
        char line[256];
        std::snprintf(line, sizeof line, "| %s | %s %g | %d | %.4f | %.3fx | %.5f |\n", name,
                      runs[i]->readout.order.c_str(), runs[i]->readout.skew, spp, seconds[i],
                      seconds[i] / seconds[0], r.rmse);
        out << line;
        if (!o.quiet) std::fputs(line, stderr);
      }
    }
  }
  std::fputs(out.str().c_str(), stdout);
  write_whole_file(o.output, out.str());
}

}  // namespace shutter
