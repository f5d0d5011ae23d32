// `shutter bench --alternatives`: the image-space methods people use instead of supersampling
// (vector blur, TAA) against it at equal time, per scene and speed, on the exact reference.
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include "app/bench_modes.h"
#include "app/bench_support.h"
#include "io/whole_file.h"
#include "objects/fence.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"

namespace shutter {

namespace {

// TAA's history is warmed up over frames 0-15; these are measured.
constexpr std::int64_t first_measured = 16, last_measured = 23;
constexpr int supersampling_counts[] = {1, 2, 4, 8, 16, 32};

// A bench scene at one of the speeds the bench tries.
struct SceneAtSpeed {
  std::string name;
  double motion;     // how far it moves a frame, in `unit`s
  std::string unit;  // "degrees" or "spacings"
  Scene scene;
  std::string label() const {
    char text[64];
    std::snprintf(text, sizeof text, unit == "degrees" ? "%g° a frame" : "%.2f spacings a frame",
                  motion);
    return text;
  }
};

std::vector<SceneAtSpeed> scenes_at_speeds(const std::string& scenes_dir) {
  std::vector<SceneAtSpeed> out;
  for (const double degrees : {0.0, 0.5, 2.0, 5.0, 10.0, 20.0, 45.0}) {
    Scene scene = load_scene(scenes_dir + "/benchmark_wheel.toml");
    scene.animation.frames = last_measured + 1;
    Wheel& wheel = scene.object<Wheel>(0);
    wheel.speed_start = wheel.speed_end = degrees / 360 * scene.animation.fps;
    out.push_back({"benchmark_wheel", degrees, "degrees", std::move(scene)});
  }
  for (const double share : {0.0, 0.1, 0.3, 1.0}) {
    Scene scene = load_scene(scenes_dir + "/picket_fence.toml");
    Fence& fence = scene.object<Fence>(0);
    fence.velocity *= share;
    const double spacings = fence.velocity / (fence.spacing * scene.animation.fps);
    out.push_back({"picket_fence", spacings, "spacings", std::move(scene)});
  }
  return out;
}

BenchMethod bench_method(const std::string& label, const std::string& integrator, int spp) {
  BenchMethod m;
  m.label = label;
  m.integrator = integrator;
  m.pattern = {.name = "sobol", .dims = 3, .space_time = SpaceTime::Motion};
  m.spp = m.parameter = spp;
  return m;
}

struct AlternativeRun {
  BenchMethod method;
  BenchResult result;
  double seconds_per_frame() const {
    return result.wall_seconds / static_cast<double>(last_measured - first_measured + 1);
  }
};

// Supersampling's most samples a pixel that take no longer than `alternative` a frame (its
// fewest where even those take longer).
const AlternativeRun& at_equal_time(const std::vector<AlternativeRun>& supersampled,
                                    const AlternativeRun& alternative) {
  const AlternativeRun* best = &supersampled.front();
  for (const AlternativeRun& s : supersampled) {
    if (s.seconds_per_frame() <= alternative.seconds_per_frame()) best = &s;
  }
  return *best;
}

// Which of the method and supersampling at its time has the lower figure.
const char* lower(double method_figure, double supersampling_figure, const BenchMethod& m) {
  return method_figure < supersampling_figure ? m.label.c_str() : "supersampling";
}

}  // namespace

void run_alternatives_bench(const BenchOptions& o) {
  std::vector<std::int64_t> frames;
  for (std::int64_t f = first_measured; f <= last_measured; ++f) frames.push_back(f);
  std::ostringstream table, csv;
  table << "# shutter bench --alternatives: 180-degree box shutter, frames 16-23 (TAA's history "
           "from frame 0), RMSE and flicker against the exact reference, seconds a frame the "
           "faster of two passes; supersampling is Sobol' shaped to motion at the most "
           "samples a pixel that take no longer than the method\n\n"
           "| scene | motion | method | s/frame | RMSE | flicker | supersampling at equal time "
           "| its RMSE | its flicker | lower RMSE | lower flicker |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "scene,motion_per_frame,unit,method,spp,seconds_per_frame,rmse,flicker\n";
  for (SceneAtSpeed& s : scenes_at_speeds(o.scenes_dir)) {
    const RenderSettings settings{.width = 320,
                                  .height = s.scene.camera.height * 320 / s.scene.camera.width,
                                  .seed = o.seed,
                                  .shutter = Shutter::from_angle(180)};
    const BenchScene bench = bench_scene(std::move(s.scene), s.name, frames, settings, o.cache);
    EmbreeDevice device;
    const SceneGeometry geometry(device, bench.scene);
    auto measure = [&](const BenchMethod& m) {
      AlternativeRun result{m, run_bench_method(m, bench, geometry)};
      char line[256];
      std::snprintf(line, sizeof line, "%s,%g,%s,%s,%d,%.5f,%.5f,%.5f\n", s.name.c_str(), s.motion,
                    s.unit.c_str(), m.label.c_str(), m.spp, result.seconds_per_frame(),
                    result.result.rmse, result.result.flicker);
      csv << line;
      if (!o.quiet) std::fputs(line, stderr);
      return result;
    };
    std::vector<AlternativeRun> supersampled;
    for (const int spp : supersampling_counts) {
      supersampled.push_back(measure(bench_method("supersampling", "pattern", spp)));
    }
    for (const BenchMethod& m : {bench_method("vector blur 4 spp", "vector-blur", 4),
                                 bench_method("TAA 1 spp", "taa", 1)}) {
      const AlternativeRun alternative = measure(m);
      const AlternativeRun& equal = at_equal_time(supersampled, alternative);
      char row[512];
      std::snprintf(
          row, sizeof row,
          "| %s | %s | %s | %.4f | %.4f | %.4f | %d spp, %.4f s | %.4f | %.4f | %s | %s |\n",
          s.name.c_str(), s.label().c_str(), m.label.c_str(), alternative.seconds_per_frame(),
          alternative.result.rmse, alternative.result.flicker, equal.method.spp,
          equal.seconds_per_frame(), equal.result.rmse, equal.result.flicker,
          lower(alternative.result.rmse, equal.result.rmse, m),
          lower(alternative.result.flicker, equal.result.flicker, m));
      table << row;
    }
  }
  std::fputs(table.str().c_str(), stdout);
  write_whole_file(o.output, table.str());
  const std::string csv_path = o.output.substr(0, o.output.rfind('.')) + ".csv";
  write_whole_file(csv_path, csv.str());
}

}  // namespace shutter
