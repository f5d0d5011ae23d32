#include <algorithm>
#include <cstdio>
#include <sstream>

#include "app/bench_modes.h"
#include "app/bench_support.h"
#include "io/whole_file.h"
#include "render/embree_device.h"

namespace shutter {

namespace {

// pbrt-v3 on the equivalent wheel on this machine's two cores (issue 7).
struct PbrtFigure {
  const char* pbrt_method;
  double rmse;
  double seconds;
};
constexpr PbrtFigure pbrt_figures[] = {{"64 spp stratified", 0.0074, 2.6},
                                       {"256 spp Sobol", 0.0024, 14.8}};

}  // namespace

void run_pbrt_comparison(const BenchOptions& o) {
  // The scene's own resolution, 320x240.
  const RenderSettings settings{.width = 320, .height = 240, .seed = o.seed,
                                .shutter = Shutter::from_angle(360)};
  const BenchScene scene = load_bench_scene(o.scenes_dir, "benchmark_wheel", {0}, settings,
                                            o.cache);
  EmbreeDevice device;
  const SceneGeometry geometry(device, scene.scene);
  std::vector<BenchMethod> methods;
  for (const char* name : {"jittered", "sobol"}) {
    methods.push_back({.label = name, .pattern = {.name = name, .dims = 3}});
  }
  methods.push_back({.label = "adaptive-progressive-sobol", .integrator = "adaptive",
                     .pattern = {.name = "sobol", .dims = 3},
                     .adaptive = {.refiner = "progressive"}});

  std::ostringstream out;
  char line[512];
  out << "# shutter bench --against-pbrt: scenes/benchmark_wheel.toml, 320x240, 360-degree "
         "shutter, RMSE against the exact reference\n\n"
         "| pbrt-v3 | its RMSE | its seconds | shutter method | setting | RMSE | seconds | "
         "faster |\n|---|---|---|---|---|---|---|---|\n";
  for (const PbrtFigure& target : pbrt_figures) {
    for (BenchMethod method : methods) {
      // The smallest power-of-two sample count (or max_spp) that reaches pbrt's error; the
      // time is the best of three runs of it.
      for (int n = 1; n <= 8192; n *= 2) {
        method.spp = n;
        method.adaptive.max_spp = std::max(n, method.adaptive.initial_spp);
        method.parameter = n;
        BenchResult r = run_bench_method(method, scene, geometry);
        if (r.rmse > target.rmse) continue;
        for (int repeat = 0; repeat < 2; ++repeat) {
          r.wall_seconds = std::min(r.wall_seconds,
                                    run_bench_method(method, scene, geometry).wall_seconds);
        }
        std::snprintf(line, sizeof line,
                      "| %s | %.4f | %.1f | %s | %s %d | %.4f | %.4f | %.0fx |\n",
                      target.pbrt_method, target.rmse, target.seconds, method.label.c_str(),
                      method.integrator == "adaptive" ? "max spp" : "spp", n, r.rmse,
                      r.wall_seconds, target.seconds / r.wall_seconds);
        out << line;
        if (!o.quiet) std::fputs(line, stderr);
        break;
      }
    }
  }
  std::fputs(out.str().c_str(), stdout);
  write_whole_file(o.output, out.str());
}

}  // namespace shutter
