// `shutter bench --rolling`: what a rolling shutter costs at equal samples, and the accuracy
// each readout reaches against its own exact reference.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <sstream>

#include "app/bench_modes.h"
#include "app/bench_support.h"
#include "io/whole_file.h"
#include "objects/scene_loader.h"

namespace shutter {

namespace {

constexpr int timed_frames = 24;

// Seconds a frame over frames 0 to timed_frames − 1, the faster of two passes. Over a second
// of the animation, not just the two frames the errors are measured on: a rolling shutter
// images the blades differently, so any one frame's cost differs from the global frame's by
// what it shows.
double seconds_per_frame(const BenchMethod& method, const BenchScene& bench,
                         const SceneGeometry& geometry) {
  const auto made = make_bench_integrator(method, bench, geometry);
  const auto& integrator = made.integrator;
  integrator->render(0);  // untimed, as run_bench_method's first frame
  double best = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < timed_frames; ++f) integrator->render(f);
    best = std::min(
        best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best / timed_frames;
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
         "seconds a frame over frames 0-23 (the faster of two passes), RMSE over two frames "
         "against the exact reference of the same readout\n\n"
         "| scene | readout | spp | s/frame | against global | RMSE |\n|---|---|---|---|---|---|\n";
  for (const auto& [name, frames] : scenes) {
    double global_seconds[2] = {};
    for (const Readout& readout : readouts) {
      Scene scene = load_scene(o.scenes_dir + "/" + name + ".toml");
      scene.camera.readout = readout;
      const BenchScene bench = bench_scene(std::move(scene), name, frames, settings, o.cache);
      EmbreeDevice device;
      const SceneGeometry geometry(device, bench.scene);
      for (int i = 0; i < 2; ++i) {
        BenchMethod method;
        method.label = "sobol";
        method.pattern = {.name = "sobol", .dims = 3, .space_time = SpaceTime::Motion};
        method.spp = method.parameter = i == 0 ? 16 : 64;
        const BenchResult r = run_bench_method(method, bench, geometry);
        const double seconds = seconds_per_frame(method, bench, geometry);
        if (readout.order == "none") global_seconds[i] = seconds;
        char line[256];
        std::snprintf(line, sizeof line, "| %s | %s %g | %d | %.4f | %.3fx | %.5f |\n", name,
                      readout.order.c_str(), readout.skew, method.spp, seconds,
                      seconds / global_seconds[i], r.rmse);
        out << line;
        if (!o.quiet) std::fputs(line, stderr);
      }
    }
  }
  std::fputs(out.str().c_str(), stdout);
  write_whole_file(o.output, out.str());
}

}  // namespace shutter
