#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

#include "render/frame_integrator.h"

namespace shutter {

// What one tile counted: added to the frame's totals when the tile ends, so that threads touch
// the shared counters once per tile.
struct TileCounters {
  std::uint64_t samples = 0;           // rays traced
  std::uint64_t short_pixels = 0;      // pixels the pattern gave fewer points than asked
  std::uint64_t possible_samples = 0;  // what full refinement would have traced
  std::chrono::steady_clock::duration pattern_time{};
};

// The clock and counters of one frame, filled from any thread; finish() turns them into the
// frame's FrameStats. Every integrator reports through one, so every FrameStats field means
// the same whichever integrator filled it.
class FrameMeter {
 public:
  using Clock = std::chrono::steady_clock;

  FrameMeter() : start_(Clock::now()), built_(start_) {}

  // The frame's scene is built: what came before is build time.
  void scene_built() { built_ = Clock::now(); }

  void add_tile(const TileCounters& c, Clock::duration tile_time) {
    samples_.fetch_add(c.samples, std::memory_order_relaxed);
    short_pixels_.fetch_add(c.short_pixels, std::memory_order_relaxed);
    possible_.fetch_add(c.possible_samples, std::memory_order_relaxed);
    pattern_ns_.fetch_add(nanoseconds(c.pattern_time), std::memory_order_relaxed);
    tile_ns_.fetch_add(nanoseconds(tile_time), std::memory_order_relaxed);
  }

  // Writes the totals into *stats (nothing when null); leaves the refinement map to the caller.
  void finish(FrameStats* stats) const {
    if (!stats) return;
    stats->samples = samples_.load();
    stats->short_pixels = short_pixels_.load();
    stats->possible_samples = possible_.load();
    stats->seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    stats->build_seconds = std::chrono::duration<double>(built_ - start_).count();
    stats->tile_seconds = static_cast<double>(tile_ns_.load()) * 1e-9;
    stats->pattern_seconds = static_cast<double>(pattern_ns_.load()) * 1e-9;
  }

 private:
  static std::int64_t nanoseconds(Clock::duration d) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
  }

  Clock::time_point start_, built_;
  std::atomic<std::uint64_t> samples_{0}, short_pixels_{0}, possible_{0};
  std::atomic<std::int64_t> tile_ns_{0}, pattern_ns_{0};
};

}  // namespace shutter
