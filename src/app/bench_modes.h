#pragma once

#include <cstdint>
#include <string>

namespace shutter {

struct BenchOptions {
  std::string output = "bench.csv";
  bool full = false;
  bool efficiency = false;
  bool against_cycles = false;
  bool rolling = false;
  bool passes = false;
  bool alternatives = false;
  std::string scenes_dir = "scenes";
  std::string cache = "bench-cache";
  int threads = 0;
  std::uint64_t seed = 1;
  bool quiet = false;
};

// `shutter bench --efficiency`: the renderer's samples/s against the bare Embree packet loop
// on the same rays, at 1 and 2 threads; time per phase; peak memory at 10 and 100 frames.
void run_efficiency_bench(const BenchOptions& options);

// `shutter bench --against-cycles`: Blender's Cycles at 16-1024 spp and shutter's fastest way
// to each of its errors, on the benchmark wheel and the picket fence, in one run; a markdown
// table and a CSV beside it (skipped, with the reason, where Blender is missing).
void run_cycles_comparison(const BenchOptions& options);

// `shutter bench --rolling`: time per frame under rolling shutters against the global one at
// equal samples, and each readout's RMSE against its own exact reference.
void run_rolling_bench(const BenchOptions& options);

// `shutter bench --passes`: render and encoding time of the compositing passes against the
// beauty alone, and their memory.
void run_passes_bench(const BenchOptions& options);

// `shutter bench --alternatives`: vector blur and TAA against supersampling at equal time, per
// scene and speed, against the exact reference (-o NAME.md, and NAME.csv beside it).
void run_alternatives_bench(const BenchOptions& options);

}  // namespace shutter
