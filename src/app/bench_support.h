#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "filter/pixel_filter.h"
#include "render/adaptive_settings.h"
#include "render/frame_integrator.h"
#include "render/frame_renderer.h"
#include "render/scene_geometry.h"
#include "sampling/pattern_factory.h"
#include "scene/scene.h"

namespace shutter {

// One way of rendering a frame that `shutter bench` measures: a pattern at some spp, or an
// adaptive refiner at some setting.
struct BenchMethod {
  std::string label;                   // the chart's line: "jittered", "adaptive-corners", ...
  std::string integrator = "pattern";  // pattern or adaptive
  PatternSpec pattern;
  int spp = 16;
  AdaptiveSettings adaptive;
  int parameter = 16;  // what the line varies: spp, max_spp or max_level
};

// A scene with the frames and shutter a benchmark renders, and its reference frames.
struct BenchScene {
  std::string name;
  Scene scene;
  std::vector<std::int64_t> frames;
  RenderSettings settings;     // resolution, shutter, seed; spp set per method
  std::string reference_kind;  // "exact" or "65536 spp"
  std::vector<Image> reference;
};

// Loads scenes/<name>.toml and its reference: the exact integrator's where it can, else a
// 65,536-spp jittered render, cached in cache_dir (computed once per scene, size, frames and
// shutter).
BenchScene load_bench_scene(const std::string& scenes_dir, const std::string& name,
                            std::vector<std::int64_t> frames, const RenderSettings& settings,
                            const std::string& cache_dir);
// The same for a scene already loaded (and changed: another readout, say).
BenchScene bench_scene(Scene scene, const std::string& name, std::vector<std::int64_t> frames,
                       const RenderSettings& settings, const std::string& cache_dir);

// The method's integrator for the scene, with the pattern and the box filter it holds
// references to, so that they live as long as it does.
struct BenchIntegrator {
  std::unique_ptr<Pattern> pattern;
  std::unique_ptr<BoxFilter> filter;
  std::unique_ptr<FrameIntegrator> integrator;
};
BenchIntegrator make_bench_integrator(const BenchMethod& method, const BenchScene& scene,
                                      const SceneGeometry& geometry);

struct BenchResult {
  double wall_seconds = 0, cpu_seconds = 0;  // the timed frames
  double warmup_seconds = 0;                 // the untimed frame before them
  std::uint64_t samples = 0;
  double rmse = 0, psnr = 0, flicker = 0;
};

// Renders the scene's frames with the method (no output written) and measures it. One
// untimed frame comes first (the one before the first, or the first): it builds what a method makes once per run (precomputed point
// pools, the adaptive refiner's buffers), which an animation spreads over all its frames, so
// that the timed frames are what each frame of a long render costs. The frames are timed
// twice and the faster pass kept.
BenchResult run_bench_method(const BenchMethod& method, const BenchScene& scene,
                             const SceneGeometry& geometry);

double process_cpu_seconds();

// Seconds a frame each integrator takes over frames 0 to frames − 1, the fastest of `passes`
// passes, the integrators' passes taken in turn so that the machine's drift touches them
// alike; each renders frame 0 once untimed first, as run_bench_method's first frame.
std::vector<double> interleaved_seconds_per_frame(
    const std::vector<const FrameIntegrator*>& integrators, int frames, int passes);

}  // namespace shutter
