// Points per second of every pattern in 3D at n = 16, 64 and 256, as the renderer calls them
// (one pixel key after another). Best candidate and Poisson disk are also measured designing a
// set from scratch, which the renderer does once per size and then reuses. Beside the points,
// what else a render shaped to motion pays for them: a new model cell's verdict, a moving
// packet's lookup of its cell's, and each packet's motion query.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/hash.h"
#include "filter/shutter.h"
#include "objects/scene_loader.h"
#include "render/pixel_motion_field.h"
#include "sampling/pattern_factory.h"
#include "sampling/point_set_designs.h"

namespace {

using namespace shutter;

void per_pixel(benchmark::State& state, const std::string& name, bool padded) {
  const auto pattern = make_pattern(
      {.name = name, .dims = 3, .space_time = padded ? SpaceTime::Padded : SpaceTime::Cube});
  std::vector<SamplePoint> points(static_cast<std::size_t>(state.range(0)));
  pattern->generate(0, points);  // build any precomputed set outside the timing
  int pixel = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pattern->generate(pixel_key(1, 0, pixel++, 0), points));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// `generate` on a 4x4 packet of pixels at once, as the renderer asks
// (render/frame_renderer.cpp), after one untimed call that builds whatever the pattern keeps;
// points per second, as above.
template <class Generate>
void time_packets(benchmark::State& state, const Generate& generate) {
  constexpr int packet = 16;
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<SamplePoint> points(packet * n);
  std::vector<std::size_t> placed(packet);
  std::vector<std::uint64_t> keys(packet);
  generate(keys, points, placed);
  int block = 0;
  for (auto _ : state) {
    for (int lane = 0; lane < packet; ++lane) keys[lane] = pixel_key(1, 0, block, lane);
    ++block;
    generate(keys, points, placed);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * packet * state.range(0));
}

void per_packet(benchmark::State& state, const std::string& name, bool padded) {
  const auto pattern = make_pattern(
      {.name = name, .dims = 3, .space_time = padded ? SpaceTime::Padded : SpaceTime::Cube});
  time_packets(state, [&](const auto& keys, auto& points, auto& placed) {
    pattern->generate_pixels(keys, points, placed);
  });
}

// One model cell's verdict for auto (sampling/model_verdicts.h), measured from scratch each
// time: a spoke near the wagon wheel's hub at 640x360 (eight domains wide, repeating every
// thirty-two, passing most of a period in the shutter) and a far picket (a quarter of a domain
// wide, repeating every domain, moving a tenth of one). A fresh pattern each iteration, so
// that no verdict is kept, which has met one other cell of the same n untimed: what a render
// pays for each new cell it meets, past the first (that one also draws every candidate's
// trial points for the n). Cells per second.
void model_cell(benchmark::State& state, const PixelMotion& motion) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<SamplePoint> points(n);
  std::size_t placed = 0;
  const std::uint64_t key = pixel_key(1, 0, 0, 0);
  const PixelMotion other{.slowest = 3, .fastest = 3, .bar_width = 1};
  std::unique_ptr<Pattern> pattern;  // the last one freed untimed, with the next made
  for (auto _ : state) {
    state.PauseTiming();
    pattern = make_pattern({.name = "auto", .dims = 3, .space_time = SpaceTime::Motion});
    pattern->generate_moving_pixels({&key, 1}, other, points, {&placed, 1});
    state.ResumeTiming();
    pattern->generate_moving_pixels({&key, 1}, motion, points, {&placed, 1});
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

// A moving packet of auto whose cell's verdict is kept (the untimed call measures it), as the
// renderer asks for every packet after the cell's first: the cell found from the motion, its
// verdict looked up, and the chosen candidate's points.
void moving_packet(benchmark::State& state, const PixelMotion& motion) {
  const auto pattern = make_pattern({.name = "auto", .dims = 3, .space_time = SpaceTime::Motion});
  time_packets(state, [&](const auto& keys, auto& points, auto& placed) {
    pattern->generate_moving_pixels(keys, motion, points, placed);
  });
}

// The motion of every 4x4 packet of a 640x360 frame (render/pixel_motion_field.h), as the
// renderer asks once per packet under a box filter: frame 10 of a scene in scenes/, 360°
// shutter. Packets per second.
void motion_field(benchmark::State& state, const std::string& scene_name) {
  const Scene scene =
      load_scene(std::filesystem::path(SHUTTER_SCENES_DIR) / (scene_name + ".toml"));
  constexpr int width = 640, height = 360, side = 4;
  const Camera film(scene.camera, width, height);
  const PixelMotionField field(
      scene, film, Shutter::from_angle(360).interval_of(10, scene.frame_duration()), 0.5);
  for (auto _ : state) {
    for (int y = 0; y < height; y += side) {
      for (int x = 0; x < width; x += side) benchmark::DoNotOptimize(field.at(x, y, side));
    }
  }
  state.SetItemsProcessed(state.iterations() * (width / side) * (height / side));
}

void design_best_candidate(benchmark::State& state) {
  std::uint64_t seed = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        best_candidate_sequence(3, static_cast<std::size_t>(state.range(0)), 10, seed++));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void design_poisson_disk(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::uint64_t seed = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(poisson_disk_dart_throwing(3, n, 0.7, 1, seed++, 1000 + 1000 * n));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

const bool registered = [] {
  for (const auto& name : patterns().names()) {
    benchmark::RegisterBenchmark(("per_pixel/" + name).c_str(), per_pixel, name, false)
        ->Arg(16)
        ->Arg(64)
        ->Arg(256);
  }
  benchmark::RegisterBenchmark("per_pixel/halton+padded", per_pixel, "halton", true)
      ->Arg(16)
      ->Arg(64)
      ->Arg(256);
  // What auto picks among, at the small n where a pixel's points cost most per point.
  for (const char* name : {"sobol", "hammersley", "halton"}) {
    for (const bool padded : {false, true}) {
      benchmark::RegisterBenchmark(
          ("per_packet/" + std::string(name) + (padded ? "+padded" : "")).c_str(), per_packet, name,
          padded)
          ->Arg(4)
          ->Arg(16);
    }
  }
  const PixelMotion spoke{.slowest = 29,
                          .fastest = 29,
                          .heading_x = 0.8,
                          .heading_y = 0.6,
                          .heading_known = true,
                          .bar_width = 8,
                          .bar_period = 32};
  const PixelMotion picket{.slowest = 0.1,
                           .fastest = 0.1,
                           .heading_x = 1,
                           .heading_y = 0.01,
                           .heading_known = true,
                           .bar_width = 0.25,
                           .bar_period = 1};
  for (const auto& [name, motion] : {std::pair{"spoke", spoke}, std::pair{"picket", picket}}) {
    // Each iteration's untimed pattern and trial points cost many times its cell: a tenth of a
    // second of cells keeps the run to about a minute.
    benchmark::RegisterBenchmark(("model_cell/" + std::string(name)).c_str(), model_cell, motion)
        ->Arg(4)
        ->Arg(16)
        ->Arg(64)
        ->MinTime(0.1)
        ->Unit(benchmark::kMicrosecond);
  }
  for (const auto& [name, motion] : {std::pair{"spoke", spoke}, std::pair{"picket", picket}}) {
    benchmark::RegisterBenchmark(("moving_packet/" + std::string(name)).c_str(), moving_packet,
                                 motion)
        ->Arg(4)
        ->Arg(16);
  }
  for (const char* scene : {"wagon_wheel", "slow_wheel", "picket_fence", "checkerboard"}) {
    benchmark::RegisterBenchmark(("motion_field/" + std::string(scene)).c_str(), motion_field,
                                 scene)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("design/best-candidate", design_best_candidate)
      ->Arg(16)
      ->Arg(64)
      ->Arg(256);
  benchmark::RegisterBenchmark("design/poisson-disk", design_poisson_disk)
      ->Arg(16)
      ->Arg(64)
      ->Arg(256);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
