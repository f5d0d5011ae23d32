// Points per second of every pattern in 3D at n = 16, 64 and 256, as the renderer calls them
// (one pixel key after another). Best candidate and Poisson disk are also measured designing a
// set from scratch, which the renderer does once per size and then reuses.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/hash.h"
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

// A 4x4 packet of pixels at once, as the renderer asks (render/frame_renderer.cpp); points per
// second, as above.
void per_packet(benchmark::State& state, const std::string& name, bool padded) {
  const auto pattern = make_pattern(
      {.name = name, .dims = 3, .space_time = padded ? SpaceTime::Padded : SpaceTime::Cube});
  constexpr int packet = 16;
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<SamplePoint> points(packet * n);
  std::vector<std::size_t> placed(packet);
  std::vector<std::uint64_t> keys(packet);
  pattern->generate(0, {points.data(), n});
  int block = 0;
  for (auto _ : state) {
    for (int lane = 0; lane < packet; ++lane) keys[lane] = pixel_key(1, 0, block, lane);
    ++block;
    pattern->generate_pixels(keys, points, placed);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * packet * state.range(0));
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
