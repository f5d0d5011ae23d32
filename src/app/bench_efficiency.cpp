#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/bench_modes.h"
#include "app/bench_support.h"
#include "io/make_sink.h"
#include "io/whole_file.h"
#include "render/bare_trace_loop.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
#include "objects/scene_loader.h"

namespace shutter {

namespace {

// The process's peak resident memory so far (VmHWM), in MiB.
double peak_resident_mib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0;
}

struct Throughput {
  double renderer_samples_per_second = 0, bare_rays_per_second = 0;
  double frame_seconds = 0, build_seconds = 0, pattern_seconds = 0, trace_filter_seconds = 0;
};

// Renders `frames` and traces the same rays bare, at the current thread limit. Phase times
// are per frame; the pattern and trace shares are thread time divided by the threads.
Throughput measure(const SceneGeometry& geometry, const Pattern& pattern,
                   const RenderSettings& settings, std::int64_t first, int frames,
                   int threads) {
  const BoxFilter box;
  const FrameRenderer renderer(geometry, pattern, box, settings);
  Throughput t;
  std::uint64_t samples = 0, rays = 0;
  double render_seconds = 0, bare_seconds = 0, tile = 0, pattern_time = 0, build = 0;
  for (std::int64_t f = first; f < first + frames; ++f) {
    FrameStats stats;
    renderer.render(f, &stats);
    samples += stats.samples;
    render_seconds += stats.seconds;
    tile += stats.tile_seconds;
    pattern_time += stats.pattern_seconds;
    build += stats.build_seconds;
    const BareTraceResult bare = time_bare_trace_loop(geometry, pattern, box.radius(), settings, f);
    rays += bare.rays;
    bare_seconds += bare.seconds;
  }
  t.renderer_samples_per_second = samples / render_seconds;
  t.bare_rays_per_second = rays / bare_seconds;
  t.frame_seconds = render_seconds / frames;
  t.build_seconds = build / frames;
  t.pattern_seconds = pattern_time / threads / frames;
  t.trace_filter_seconds = (tile - pattern_time) / threads / frames;
  return t;
}

// CPU seconds per frame to encode `frames` into `path`, from opening the encoder to writing
// the trailer, on every thread the encoder runs (nothing else runs meanwhile): what encoding
// takes from the cores a render shares with it.
double encode_cpu_seconds(const std::string& path, const std::vector<Image>& frames, double fps) {
  // The least of three runs: on a shared machine noise only ever adds time.
  double least = std::numeric_limits<double>::infinity();
  for (int run = 0; run < 3; ++run) {
    const double start = process_cpu_seconds();
    auto sink = make_sink(path, {.width = frames[0].width(), .height = frames[0].height(),
                                 .fps = fps});
    for (std::size_t f = 0; f < frames.size(); ++f) {
      sink->write(static_cast<std::int64_t>(f), frames[f]);
    }
    sink->finish();
    least = std::min(least, process_cpu_seconds() - start);
    std::filesystem::remove(path);
  }
  return least / static_cast<double>(frames.size());
}

}  // namespace

void run_efficiency_bench(const BenchOptions& o) {
  const Scene scene = load_scene(o.scenes_dir + "/wagon_wheel.toml");
  EmbreeDevice device;
  const SceneGeometry geometry(device, scene);
  const auto jittered = make_pattern({.name = "jittered", .dims = 3});
  std::filesystem::create_directories(o.cache);
  std::ostringstream out;
  char line[512];
  out << "# shutter bench --efficiency: wagon wheel, frames 40-49 (encoding: 40-63), 16 "
         "jittered samples per pixel, 360-degree shutter\n\n";
  // Memory first, before anything else has raised the peak: a 1280x720 render streaming to
  // H.264, peak resident memory after 10, 50 and 100 frames. (At presets with a lookahead
  // libx264 holds up to about 40 frames, so the peak settles after those.)
  const RenderSettings streaming{.width = 1280, .height = 720, .samples_per_pixel = 16,
                                 .seed = o.seed, .shutter = Shutter::from_angle(360)};
  const BoxFilter box;
  const FrameRenderer renderer(geometry, *jittered, box, streaming);
  const std::string video = o.cache + "/memory.mp4";
  {
    auto sink = make_sink(video, {.width = 1280, .height = 720, .fps = 24});
    double at_10 = 0, at_50 = 0;
    for (int f = 0; f < 100; ++f) {
      sink->write(f, renderer.render(f));
      if (f == 9) at_10 = peak_resident_mib();
      if (f == 49) at_50 = peak_resident_mib();
    }
    sink->finish();
    std::snprintf(line, sizeof line,
                  "Peak resident memory, 1280x720 to H.264: %.0f MiB after 10 frames, %.0f MiB "
                  "after 50, %.0f MiB after 100.\n\n",
                  at_10, at_50, peak_resident_mib());
    out << line;
  }
  std::filesystem::remove(video);
  out << "| resolution | threads | renderer M samples/s | bare rtcIntersect16 M rays/s | "
         "efficiency | s/frame | build | pattern | trace+filter | encode H.264 (CPU) | encode FFV1 "
         "(CPU) |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
  double one_thread[2] = {};
  for (auto [width, height] : {std::pair{1280, 720}, std::pair{640, 360}}) {
    const RenderSettings settings{.width = width, .height = height, .samples_per_pixel = 16,
                                  .seed = o.seed, .shutter = Shutter::from_angle(360)};
    // A second of the animation: real, distinct frames (identical ones cost an encoder
    // almost nothing after the first), with the encoder's start and flush spread over them.
    std::vector<Image> second;
    const FrameRenderer frame_renderer(geometry, *jittered, box, settings);
    for (std::int64_t f = 40; f < 64; ++f) second.push_back(frame_renderer.render(f));
    const double h264 = encode_cpu_seconds(o.cache + "/efficiency.mp4", second, 24);
    const double ffv1 = encode_cpu_seconds(o.cache + "/efficiency.mkv", second, 24);
    second.clear();  // not held through the throughput runs below
    for (int threads : {1, 2}) {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      const Throughput t = measure(geometry, *jittered, settings, 40, 10, threads);
      if (threads == 1) one_thread[width == 640] = t.renderer_samples_per_second;
      std::snprintf(line, sizeof line,
                    "| %dx%d | %d | %.1f | %.1f | %.0f%% | %.3f | %.4f | %.4f | %.4f | %.4f | "
                    "%.4f |\n",
                    width, height, threads, t.renderer_samples_per_second * 1e-6,
                    t.bare_rays_per_second * 1e-6,
                    100 * t.renderer_samples_per_second / t.bare_rays_per_second,
                    t.frame_seconds, t.build_seconds, t.pattern_seconds, t.trace_filter_seconds,
                    h264, ffv1);
      out << line;
      if (threads == 2) {
        std::snprintf(line, sizeof line,
                      "|  | 2 vs 1 | %.2fx | | | | build+pattern+H.264 encode: %.1f%% of "
                      "the frame's machine time |\n",
                      t.renderer_samples_per_second / one_thread[width == 640],
                      100 * (t.build_seconds + t.pattern_seconds + h264 / threads) /
                          t.frame_seconds);
        out << line;
      }
    }
  }

  std::fputs(out.str().c_str(), stdout);
  write_whole_file(o.output, out.str());
}

}  // namespace shutter
