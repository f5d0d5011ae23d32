#include "app/bench_support.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "analysis/image_metrics.h"
#include "core/error.h"
#include "io/image_file.h"
#include "objects/scene_loader.h"
#include "render/exact_renderer.h"
#include "render/integrator_registry.h"

namespace shutter {

namespace {

constexpr int stochastic_reference_spp = 65536;

std::string reference_path(const std::string& cache_dir, const std::string& name,
                           const RenderSettings& s, const Readout& readout, std::int64_t frame) {
  char text[256];
  std::snprintf(text, sizeof text, "%s/%s_%dx%d_open%.4f_close%.4f_seed%llu_%04lld",
                cache_dir.c_str(), name.c_str(), s.width, s.height, s.shutter.open(),
                s.shutter.close(), static_cast<unsigned long long>(s.seed),
                static_cast<long long>(frame));
  // A global shutter's names stay as they were, so that caches stay valid.
  const std::string rolling =
      readout.order == "none" ? "" : "_" + readout.order + std::to_string(readout.skew);
  return text + rolling + ".exr";
}

}  // namespace

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

BenchScene load_bench_scene(const std::string& scenes_dir, const std::string& name,
                            std::vector<std::int64_t> frames, const RenderSettings& settings,
                            const std::string& cache_dir) {
  return bench_scene(load_scene(scenes_dir + "/" + name + ".toml"), name, std::move(frames),
                     settings, cache_dir);
}

BenchScene bench_scene(Scene scene, const std::string& name, std::vector<std::int64_t> frames,
                       const RenderSettings& settings, const std::string& cache_dir) {
  BenchScene b{
      .name = name, .scene = std::move(scene), .frames = std::move(frames), .settings = settings};
  const BoxFilter box;
  if (ExactRenderer::unsupported(b.scene, box).empty()) {
    b.reference_kind = "exact";
    const ExactRenderer exact(b.scene, settings.width, settings.height, settings.shutter, box);
    for (std::int64_t f : b.frames) b.reference.push_back(exact.render(f));
    return b;
  }
  b.reference_kind = std::to_string(stochastic_reference_spp) + " spp";
  std::filesystem::create_directories(cache_dir);
  EmbreeDevice device;
  const SceneGeometry geometry(device, b.scene);
  const auto jittered = make_pattern({.name = "jittered", .dims = 3});
  RenderSettings reference_settings = settings;
  reference_settings.samples_per_pixel = stochastic_reference_spp;
  // A seed of its own, so the reference's noise is independent of every method's.
  reference_settings.seed = settings.seed + 0x5eed;
  const FrameRenderer renderer(geometry, *jittered, box, reference_settings);
  for (std::int64_t f : b.frames) {
    const std::string path =
        reference_path(cache_dir, name, reference_settings, b.scene.camera.readout, f);
    if (!std::filesystem::exists(path)) {
      std::fprintf(stderr, "bench: computing the %d-spp reference %s\n", stochastic_reference_spp,
                   path.c_str());
      write_image(path, renderer.render(f));
    }
    b.reference.push_back(read_image(path));
  }
  return b;
}

BenchIntegrator make_bench_integrator(const BenchMethod& method, const BenchScene& scene,
                                      const SceneGeometry& geometry) {
  BenchIntegrator b{.pattern = make_pattern(method.pattern),
                    .filter = std::make_unique<BoxFilter>(),
                    .integrator = nullptr};
  RenderSettings settings = scene.settings;
  settings.samples_per_pixel = method.spp;
  b.integrator = make_integrator(method.integrator, {.geometry = geometry,
                                                     .pattern = *b.pattern,
                                                     .filter = *b.filter,
                                                     .settings = settings,
                                                     .adaptive = method.adaptive});
  return b;
}

BenchResult run_bench_method(const BenchMethod& method, const BenchScene& scene,
                             const SceneGeometry& geometry) {
  const auto made = make_bench_integrator(method, scene, geometry);
  const auto& integrator = made.integrator;
  SequenceError error;
  BenchResult r;
  const auto warmup_start = std::chrono::steady_clock::now();
  // The frame before the first where there is one: an integrator whose frames follow from
  // the one before (taa) then renders every timed frame as it would in a run.
  integrator->render(std::max<std::int64_t>(0, scene.frames.front() - 1));
  r.warmup_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - warmup_start).count();
  // Timed twice, keeping the faster pass: on a shared machine noise only ever adds time.
  r.wall_seconds = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    const double cpu_start = process_cpu_seconds();
    double wall = 0;
    for (std::size_t i = 0; i < scene.frames.size(); ++i) {
      FrameStats stats;
      const auto start = std::chrono::steady_clock::now();
      const Image frame = integrator->render(scene.frames[i], &stats);
      wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (pass == 0) {
        r.samples += stats.samples;
        error.add(frame, scene.reference[i]);
      }
    }
    if (wall < r.wall_seconds) {
      r.wall_seconds = wall;
      r.cpu_seconds = process_cpu_seconds() - cpu_start;
    }
  }
  r.rmse = error.overall().rmse;
  r.psnr = error.overall().psnr;
  r.flicker = error.flicker();
  return r;
}

std::vector<double> interleaved_seconds_per_frame(
    const std::vector<const FrameIntegrator*>& integrators, int frames, int passes) {
  for (const FrameIntegrator* integrator : integrators) integrator->render(0);
  std::vector<double> best(integrators.size(), std::numeric_limits<double>::infinity());
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 0; i < integrators.size(); ++i) {
      const auto start = std::chrono::steady_clock::now();
      for (int f = 0; f < frames; ++f) integrators[i]->render(f);
      const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
      best[i] = std::min(best[i], took.count() / frames);
    }
  }
  return best;
}

}  // namespace shutter
