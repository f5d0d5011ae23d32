// `shutter bench --against-cycles`: Blender's Cycles and shutter side by side in one run, on
// the same scenes, each run as a user runs it (a process writing EXRs), both read back and
// measured against the same exact reference (docs/cycles.md).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "analysis/image_metrics.h"
#include "app/bench_modes.h"
#include "app/bench_support.h"
#include "app/blender_export.h"
#include "app/child_process.h"
#include "io/image_file.h"
#include "io/whole_file.h"
#include "objects/scene_loader.h"

namespace shutter {

namespace {

namespace fs = std::filesystem;

constexpr int timed_runs = 3;   // each setting's times are the best of these
constexpr int frame_count = 3;  // frames 0-2: enough for flicker

struct SceneSetup {
  const char* name;
  int width, height;
};
constexpr SceneSetup scenes[] = {{"benchmark_wheel", 320, 240}, {"picket_fence", 320, 180}};
constexpr double shutter_angle = 360;

// One renderer at one setting: its error over the frames and its times, the best of
// timed_runs each. "render" is Cycles' render calls (sync, BVH, render, file written) or
// shutter's build + render + write from --stats; "whole" the process from start to exit.
struct Measured {
  std::string renderer, method, setting;
  double rmse = 0, flicker = 0;
  double render_seconds = 0, whole_seconds = 0;
};

// Runs `command` timed_runs times; the first run's frames (dir/prefix_%04d.exr) are measured
// against the reference. render_seconds(output) reads a run's render time from what it wrote.
Measured measure(const std::string& command, const fs::path& dir, const std::string& prefix,
                 const BenchScene& reference,
                 const std::function<double(const std::string&)>& render_seconds) {
  Measured m;
  m.render_seconds = m.whole_seconds = std::numeric_limits<double>::infinity();
  for (int run = 0; run < timed_runs; ++run) {
    const ChildProcess p = run_child_process(command);
    if (p.status != 0) {
      throw std::runtime_error(
          command + "\nexited with status " + std::to_string(p.status) + ":\n" +
          p.output.substr(p.output.size() > 2000 ? p.output.size() - 2000 : 0));
    }
    m.whole_seconds = std::min(m.whole_seconds, p.seconds);
    m.render_seconds = std::min(m.render_seconds, render_seconds(p.output));
    if (run > 0) continue;
    SequenceError error;
    for (int f = 0; f < frame_count; ++f) {
      char name[64];
      std::snprintf(name, sizeof name, "%s_%04d.exr", prefix.c_str(), f);
      error.add(read_image((dir / name).string()), reference.reference[f]);
    }
    m.rmse = error.overall().rmse;
    m.flicker = error.flicker();
  }
  return m;
}

// The script prints "render call: frame N, S s" after each frame. (Not std::regex: GCC 12
// warns falsely inside it under the sanitizer build's optimisation.)
double cycles_render_seconds(const std::string& output) {
  static constexpr std::string_view mark = "render call: frame ";
  double sum = 0;
  for (auto at = output.find(mark); at != std::string::npos; at = output.find(mark, at + 1)) {
    const auto comma = output.find(", ", at);
    if (comma != std::string::npos) sum += std::strtod(output.c_str() + comma + 2, nullptr);
  }
  return sum;
}

double shutter_render_seconds(const fs::path& stats_file) {
  std::ifstream in(stats_file);
  const auto stats = nlohmann::json::parse(in);
  double sum = 0;
  for (const auto& frame : stats.at("frames")) {
    sum += frame.at("build_seconds").get<double>() + frame.at("render_seconds").get<double>() +
           frame.at("write_seconds").get<double>();
  }
  return sum;
}

std::string shell_quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::string thread_option(int threads) {
  return threads > 0 ? " --threads " + std::to_string(threads) : "";
}

void report(const SceneSetup& s, const Measured& m, const BenchOptions& o) {
  if (o.quiet) return;
  std::fprintf(stderr, "%s %s %s %s: rmse %.5f, render %.3f s, whole %.3f s\n", s.name,
               m.renderer.c_str(), m.method.c_str(), m.setting.c_str(), m.rmse, m.render_seconds,
               m.whole_seconds);
}

// Cycles at 16 to 1024 spp, Sobol' and PMJ, with and without its adaptive sampling (at
// Blender's default noise threshold).
std::vector<Measured> cycles_runs(const SceneSetup& s, const BenchScene& reference,
                                  const fs::path& dir, const BenchOptions& o) {
  const fs::path script = dir / (std::string(s.name) + ".py");
  write_whole_file(script.string(),
                   blender_scene_script(reference.scene, Shutter::from_angle(shutter_angle)));
  std::vector<Measured> runs;
  for (const char* sampler : {"sobol", "pmj"}) {
    for (const double threshold : {0.0, 0.01}) {
      for (int spp = 16; spp <= 1024; spp *= 4) {
        const std::string command =
            "blender -b --factory-startup --python " + shell_quoted(script) + " -- --output " +
            shell_quoted(dir / "cycles_%04d.exr") + " --frames 0-" +
            std::to_string(frame_count - 1) + " --resolution " + std::to_string(s.width) + "x" +
            std::to_string(s.height) + " --spp " + std::to_string(spp) + " --sampler " + sampler +
            " --seed 0" + (threshold > 0 ? " --adaptive-threshold 0.01" : "") +
            thread_option(o.threads);
        Measured m = measure(command, dir, "cycles", reference, cycles_render_seconds);
        m.renderer = "cycles";
        m.method = std::string(sampler) + (threshold > 0 ? "-adaptive" : "");
        m.setting = std::to_string(spp) + " spp";
        report(s, m, o);
        runs.push_back(m);
      }
    }
  }
  return runs;
}

// A shutter method: its options at budget n, and the budgets it takes.
struct ShutterMethod {
  const char* name;
  const char* options;  // before the budget
  const char* budget;   // the option n goes to
  int smallest, largest;
  bool powers_of_two;  // the option takes nothing else
};
constexpr ShutterMethod shutter_methods[] = {
    {"default", "", "--spp", 1, 65536, false},  // auto, shaped to motion
    {"jittered", "--pattern jittered", "--spp", 1, 65536, false},
    {"adaptive-progressive-sobol", "--integrator adaptive --refiner progressive --pattern sobol",
     "--max-spp", 4, 65536, false},
    // The corner refiner's budget is two-dimensional: a few levels, each at 1 to 64 instants.
    {"adaptive-corners-level-0", "--integrator adaptive --max-level 0", "--max-instants", 1, 64,
     true},
    {"adaptive-corners-level-1", "--integrator adaptive --max-level 1", "--max-instants", 1, 64,
     true},
    {"adaptive-corners-level-2", "--integrator adaptive --max-level 2", "--max-instants", 1, 64,
     true}};

// The budgets a method is tried at: 2^(k/2) rounded, so that the cheapest one that reaches an
// error is at most about 1.4 times what that error needs (powers of two left up to 2x), or the
// powers of two where the option takes only those.
std::vector<int> budgets_of(const ShutterMethod& method) {
  std::vector<int> budgets;
  for (int k = 0;; ++k) {
    const int n = static_cast<int>(std::lround(std::exp2(method.powers_of_two ? k : k / 2.0)));
    if (n > method.largest) return budgets;
    if (n >= method.smallest && (budgets.empty() || n != budgets.back())) budgets.push_back(n);
  }
}

// Each method at half-octave budgets, until it is below the smallest error Cycles reached.
std::vector<Measured> shutter_runs(const SceneSetup& s, const BenchScene& reference,
                                   double target_rmse, const fs::path& dir, const BenchOptions& o) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const fs::path stats = dir / "stats.json";
  std::vector<Measured> runs;
  for (const ShutterMethod& method : shutter_methods) {
    for (const int n : budgets_of(method)) {
      const std::string command =
          shell_quoted(self) + " render " +
          shell_quoted(fs::path(o.scenes_dir) / (std::string(s.name) + ".toml")) + " -o " +
          shell_quoted(dir / "shutter_%04d.exr") + " --frames 0-" +
          std::to_string(frame_count - 1) + " --resolution " + std::to_string(s.width) + "x" +
          std::to_string(s.height) + " --shutter-angle " + std::to_string(shutter_angle) + " " +
          method.options + " " + method.budget + " " + std::to_string(n) + " --seed " +
          std::to_string(o.seed) + " --stats " + shell_quoted(stats) + thread_option(o.threads);
      Measured m = measure(command, dir, "shutter", reference,
                           [&](const std::string&) { return shutter_render_seconds(stats); });
      m.renderer = "shutter";
      m.method = method.name;
      m.setting = std::string(method.budget + 2) + " " + std::to_string(n);
      report(s, m, o);
      runs.push_back(m);
      if (m.rmse <= target_rmse) break;
    }
  }
  return runs;
}

// The cheapest budget of `method` whose error is at most `rmse` (the runs are in budget
// order), or none.
const Measured* first_reaching(const std::vector<Measured>& runs, const std::string& method,
                               double rmse) {
  for (const Measured& m : runs) {
    if (m.method == method && m.rmse <= rmse) return &m;
  }
  return nullptr;
}

// Of every method's cheapest setting that reaches `rmse`, the fastest by render time.
const Measured* fastest_reaching(const std::vector<Measured>& runs, double rmse) {
  const Measured* best = nullptr;
  for (const ShutterMethod& method : shutter_methods) {
    const Measured* m = first_reaching(runs, method.name, rmse);
    if (m && (!best || m->render_seconds < best->render_seconds)) best = m;
  }
  return best;
}

struct SceneRuns {
  std::string scene;
  std::vector<Measured> cycles, shutter;
};

void write_csv(const std::vector<SceneRuns>& all, const std::string& path) {
  std::ostringstream csv;
  csv << "scene,renderer,method,setting,rmse,flicker,render_seconds,whole_seconds\n";
  char row[256];
  for (const SceneRuns& s : all) {
    for (const auto* runs : {&s.cycles, &s.shutter}) {
      for (const Measured& m : *runs) {
        std::snprintf(row, sizeof row, "%s,%s,%s,%s,%.6g,%.6g,%.4f,%.4f\n", s.scene.c_str(),
                      m.renderer.c_str(), m.method.c_str(), m.setting.c_str(), m.rmse, m.flicker,
                      m.render_seconds, m.whole_seconds);
        csv << row;
      }
    }
  }
  write_whole_file(path, csv.str());
}

// Each Cycles setting beside shutter's fastest way to its error.
void write_matches(const std::vector<SceneRuns>& all, std::ostringstream& md) {
  md << "| scene | Cycles | RMSE | flicker | render / whole s | shutter | RMSE | flicker | "
        "render / whole s | faster: render / whole |\n|---|---|---|---|---|---|---|---|---|---|\n";
  char row[512];
  for (const SceneRuns& s : all) {
    for (const Measured& c : s.cycles) {
      const Measured* m = fastest_reaching(s.shutter, c.rmse);
      std::snprintf(row, sizeof row, "| %s | %s %s | %.4f | %.4f | %.2f / %.2f | ", s.scene.c_str(),
                    c.method.c_str(), c.setting.c_str(), c.rmse, c.flicker, c.render_seconds,
                    c.whole_seconds);
      md << row;
      if (!m) {
        md << "not reached | | | | |\n";
        continue;
      }
      std::snprintf(row, sizeof row, "%s, %s | %.4f | %.4f | %.3f / %.3f | %.1fx / %.1fx |\n",
                    m->method.c_str(), m->setting.c_str(), m->rmse, m->flicker, m->render_seconds,
                    m->whole_seconds, c.render_seconds / m->render_seconds,
                    c.whole_seconds / m->whole_seconds);
      md << row;
    }
  }
}

// At each sample count, the Cycles setting that comes closest to shutter: the smallest ratio
// of its time to shutter's fastest way to its error, render and whole process apart.
void write_summary(const std::vector<SceneRuns>& all, std::ostringstream& md) {
  md << "\n| scene | Cycles spp | render vs render (against Cycles') | whole vs whole "
        "(against) |\n|---|---|---|---|\n";
  char row[512];
  for (const SceneRuns& s : all) {
    for (int spp = 16; spp <= 1024; spp *= 4) {
      double render = std::numeric_limits<double>::infinity(), whole = render;
      std::string render_by = "none reached", whole_by = "none reached";
      for (const Measured& c : s.cycles) {
        const Measured* m = fastest_reaching(s.shutter, c.rmse);
        if (!m || c.setting != std::to_string(spp) + " spp") continue;
        if (c.render_seconds / m->render_seconds < render) {
          render = c.render_seconds / m->render_seconds;
          render_by = c.method;
        }
        if (c.whole_seconds / m->whole_seconds < whole) {
          whole = c.whole_seconds / m->whole_seconds;
          whole_by = c.method;
        }
      }
      std::snprintf(row, sizeof row, "| %s | %d | %.1fx (%s) | %.1fx (%s) |\n", s.scene.c_str(),
                    spp, render, render_by.c_str(), whole, whole_by.c_str());
      md << row;
    }
  }
}

}  // namespace

void run_cycles_comparison(const BenchOptions& o) {
  const ChildProcess blender = run_child_process("blender --version");
  if (blender.status != 0) {
    std::fputs(
        "shutter bench --against-cycles: skipped: no blender on the PATH "
        "(scripts/deps.sh installs Debian's)\n",
        stderr);
    return;
  }
  const fs::path dir = fs::temp_directory_path() / ("shutter-cycles-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<SceneRuns> all;
  for (const SceneSetup& s : scenes) {
    const RenderSettings settings{.width = s.width,
                                  .height = s.height,
                                  .seed = o.seed,
                                  .shutter = Shutter::from_angle(shutter_angle)};
    std::vector<std::int64_t> frames;
    for (int f = 0; f < frame_count; ++f) frames.push_back(f);
    const BenchScene reference = load_bench_scene(o.scenes_dir, s.name, frames, settings, o.cache);
    SceneRuns runs{.scene = s.name, .cycles = {}, .shutter = {}};
    runs.cycles = cycles_runs(s, reference, dir, o);
    double target = std::numeric_limits<double>::infinity();
    for (const Measured& c : runs.cycles) target = std::min(target, c.rmse);
    runs.shutter = shutter_runs(s, reference, target, dir, o);
    all.push_back(std::move(runs));
  }
  fs::remove_all(dir);
  std::ostringstream md;
  md << "# shutter bench --against-cycles: Cycles ("
     << blender.output.substr(0, blender.output.find('\n'))
     << ") and shutter in one run, "
        "frames 0-"
     << frame_count - 1
     << ", 360-degree box shutter, box filter 1 px, RMSE and "
        "flicker against the exact reference; times the best of "
     << timed_runs << " runs\n\n";
  write_matches(all, md);
  write_summary(all, md);
  const std::string md_path = fs::path(o.output).replace_extension(".md").string();
  write_whole_file(md_path, md.str());
  write_csv(all, fs::path(o.output).replace_extension(".csv").string());
  std::fputs(md.str().c_str(), stdout);
}

}  // namespace shutter
