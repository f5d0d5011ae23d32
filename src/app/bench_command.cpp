#include <tbb/global_control.h>
#include <tbb/info.h>

#include <cstdio>
#include <sstream>

#include "app/bench_modes.h"
#include "app/bench_support.h"
#include "app/commands.h"
#include "app/option_checks.h"
#include "io/output_check.h"
#include "io/whole_file.h"
#include "render/embree_device.h"

namespace shutter {

namespace {

// The matrix: which methods, at which settings, on which scenes and frames.
struct Matrix {
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> scenes;
  std::vector<BenchMethod> methods;
  double shutter_angle = 360;  // open for the whole frame: where motion blur matters most
  int width, height;
};

std::vector<std::int64_t> frames(std::int64_t first, int count) {
  std::vector<std::int64_t> f;
  for (int i = 0; i < count; ++i) f.push_back(first + i);
  return f;
}

Matrix make_matrix(bool full) {
  Matrix m;
  const int frame_count = 2;
  // Frames where the wheel turns fast (past the first frozen speed), the fence moves about
  // one picket spacing per frame, and the checkerboard recedes.
  m.scenes = {{"wagon_wheel", frames(40, frame_count)},
              {"slow_wheel", frames(10, frame_count)},
              {"picket_fence", frames(20, frame_count)},
              {"checkerboard", frames(10, frame_count)}};
  m.width = full ? 320 : 160;
  m.height = full ? 180 : 90;
  std::vector<int> spps;
  for (int n = 1; n <= (full ? 256 : 64); n *= full ? 2 : 4) spps.push_back(n);
  // Each pattern as the commands sample it (shaped to motion, labelled by its name), and the
  // strongest patterns also as space-time cubes and padded ("jittered-cube").
  using Line = std::pair<std::string, SpaceTime>;
  std::vector<Line> lines = {{"regular", SpaceTime::Motion},
                             {"random", SpaceTime::Motion},
                             {"n-rooks", SpaceTime::Motion},
                             {"halton", SpaceTime::Motion},
                             {"auto", SpaceTime::Motion}};
  if (full) {
    lines = {};
    for (const auto& name : patterns().names()) lines.push_back({name, SpaceTime::Motion});
  }
  for (const char* name :
       full ? std::vector<const char*>{"jittered", "halton", "sobol", "best-candidate"}
            : std::vector<const char*>{"jittered", "sobol"}) {
    if (!full) lines.push_back({name, SpaceTime::Motion});
    lines.push_back({name, SpaceTime::Cube});
    lines.push_back({name, SpaceTime::Padded});
  }
  for (const auto& [name, mode] : lines) {
    for (int spp : spps) {
      // Member by member: GCC 12 warns of an uninitialised string when a designated
      // initialiser leaves AdaptiveSettings to its defaults.
      BenchMethod method;
      method.label = name;
      if (mode != SpaceTime::Motion) method.label += "-" + space_time_name(mode);
      method.pattern = {.name = name, .dims = 3, .space_time = mode};
      method.spp = method.parameter = spp;
      m.methods.push_back(method);
    }
  }
  for (int most = 16; most <= (full ? 1024 : 256); most *= full ? 2 : 4) {
    m.methods.push_back({.label = "adaptive-progressive-sobol",
                         .integrator = "adaptive",
                         .pattern = {.name = "sobol", .dims = 3},
                         .adaptive = {.refiner = "progressive", .max_spp = most},
                         .parameter = most});
  }
  // Small budgets: the refiner started from fewer initial points, to few points at most.
  for (int initial : {1, 2}) {
    for (int most = 4; full && most <= 32; most *= 2) {
      m.methods.push_back(
          {.label = "adaptive-progressive-sobol-from-" + std::to_string(initial),
           .integrator = "adaptive",
           .pattern = {.name = "sobol", .dims = 3},
           .adaptive = {.refiner = "progressive", .initial_spp = initial, .max_spp = most},
           .parameter = most});
    }
  }
  for (int level = full ? 0 : 1; level <= (full ? 4 : 3); ++level) {
    m.methods.push_back({.label = "adaptive-corners",
                         .integrator = "adaptive",
                         .adaptive = {.refiner = "corners", .max_level = level},
                         .parameter = level});
  }
  return m;
}

void run_matrix(const BenchOptions& o, int threads) {
  const Matrix m = make_matrix(o.full);
  std::ostringstream csv;
  csv << "scene,reference,method,integrator,pattern,space_time,parameter,spp_mean,shutter_angle,"
         "width,height,frames,threads,wall_seconds,cpu_seconds,samples,samples_per_second,"
         "rmse,psnr,flicker,warmup_seconds\n";
  const double angle = m.shutter_angle;
  for (const auto& [name, frame_list] : m.scenes) {
    const RenderSettings settings{
        .width = m.width, .height = m.height, .seed = o.seed, .shutter = Shutter(0, angle / 360)};
    const BenchScene scene = load_bench_scene(o.scenes_dir, name, frame_list, settings, o.cache);
    EmbreeDevice device;
    const SceneGeometry geometry(device, scene.scene);
    for (const BenchMethod& method : m.methods) {
      const BenchResult r = run_bench_method(method, scene, geometry);
      const double pixels =
          static_cast<double>(m.width) * m.height * static_cast<double>(frame_list.size());
      char row[512];
      std::snprintf(row, sizeof row,
                    "%s,%s,%s,%s,%s,%s,%d,%.3f,%g,%d,%d,%zu,%d,%.6f,%.6f,%llu,%.0f,%.6g,%.4f,"
                    "%.6g,%.6f\n",
                    name.c_str(), scene.reference_kind.c_str(), method.label.c_str(),
                    method.integrator.c_str(), method.pattern.name.c_str(),
                    space_time_name(method.pattern.space_time).c_str(), method.parameter,
                    r.samples / pixels, angle, m.width, m.height, frame_list.size(), threads,
                    r.wall_seconds, r.cpu_seconds, static_cast<unsigned long long>(r.samples),
                    r.wall_seconds > 0 ? r.samples / r.wall_seconds : 0.0, r.rmse, r.psnr,
                    r.flicker, r.warmup_seconds);
      csv << row;
      if (!o.quiet) {
        std::fprintf(stderr, "%-13s %4g° %-27s %5d  %8.4f s  rmse %.5f\n", name.c_str(), angle,
                     method.label.c_str(), method.parameter, r.wall_seconds, r.rmse);
      }
    }
  }
  write_whole_file(o.output, csv.str());
}

// The modes that replace the matrix, each a flag.
struct BenchMode {
  std::string name;
  std::string help;
  bool BenchOptions::*flag;
  void (*run)(const BenchOptions&);
};

const std::vector<BenchMode>& bench_modes() {
  static const std::vector<BenchMode> modes{
      {"--efficiency", "Instead: the renderer against a bare Embree packet loop, phases and memory",
       &BenchOptions::efficiency, run_efficiency_bench},
      {"--against-cycles",
       "Instead: Blender's Cycles and shutter's time to its errors, in one "
       "run, on the benchmark wheel and the picket fence (-o NAME.md, and "
       "NAME.csv beside it)",
       &BenchOptions::against_cycles, run_cycles_comparison},
      {"--rolling",
       "Instead: rolling shutters' time per frame against the global one, and "
       "their errors",
       &BenchOptions::rolling, run_rolling_bench},
      {"--passes",
       "Instead: the compositing passes' render and encoding time against the beauty "
       "alone, and their memory",
       &BenchOptions::passes, run_passes_bench},
      {"--alternatives",
       "Instead: vector blur and TAA against supersampling at equal time, per "
       "scene and speed (-o NAME.md, and NAME.csv beside it)",
       &BenchOptions::alternatives, run_alternatives_bench}};
  return modes;
}

void run_bench(const BenchOptions& o) {
  check_can_write("-o", o.output);
  const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  for (const BenchMode& mode : bench_modes()) {
    if (o.*mode.flag) return mode.run(o);
  }
  run_matrix(o, threads);
}

}  // namespace

void add_bench_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Measure speed against accuracy: a matrix of scenes, methods and sample counts");
  cmd->add_option("-o,--output", o->output, "CSV (matrix) or table (other modes) to write")
      ->capture_default_str();
  cmd->add_flag("--full", o->full,
                "The larger matrix docs/performance.md's charts come from (320x180, every pattern, "
                "1-256 spp)");
  for (const BenchMode& mode : bench_modes())
    cmd->add_flag(mode.name, o.get()->*mode.flag, mode.help);
  cmd->add_option("--scenes", o->scenes_dir, "Folder of the scenes")->capture_default_str();
  cmd->add_option("--cache", o->cache, "Folder for cached stochastic references")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")
      ->check(whole_number(0, 1024));
  cmd->add_option("--seed", o->seed, "Seed of every method's samples")->check(whole_number_64());
  cmd->add_flag("-q,--quiet", o->quiet, "No line per run");
  cmd->callback([&action, o] { action = [o] { run_bench(*o); }; });
}

}  // namespace shutter
