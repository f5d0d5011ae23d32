#pragma once

#include <cstdint>
#include <span>

#include "core/hash.h"

namespace shutter {

// Vigna's SplitMix64: a Weyl sequence (state += γ) through mix64. Output i depends on the state
// only through that addition, so the CPU computes consecutive outputs in parallel, and fill()
// is a loop the compiler vectorises: per-pixel patterns draw all their randomness that way.
// Constructed from a 64-bit key such as pixel_key(), and a stream to tell apart several
// sequences drawn from one key.
class SplitMix64 {
 public:
  static constexpr std::uint64_t gamma = 0x9e3779b97f4a7c15ULL;

  // The key is already well mixed (pixel_key), and streams are constants: offsetting the state
  // by a mixed constant costs a pixel no latency, and two sequences coincide only if their
  // states differ by a multiple of γ smaller than their length, a chance of about 2^-57.
  explicit constexpr SplitMix64(std::uint64_t key, std::uint64_t stream = 0)
      : state_(key + mix64(stream)) {}

  constexpr std::uint64_t next_u64() {
    state_ += gamma;
    return mix64(state_);
  }

  // The next out.size() outputs, exactly as that many next_u64() calls would give them.
  void fill(std::span<std::uint64_t> out);
  // Skips the next count outputs, as that many next_u64() calls would.
  constexpr void discard(std::uint64_t count) { state_ += count * gamma; }
  // The first n outputs of SplitMix64(keys[p], stream) for every key, to out[p·n, (p+1)·n):
  // several pixels' draws in one vectorised loop.
  static void fill_each(std::span<const std::uint64_t> keys, std::size_t n, std::uint64_t* out,
                        std::uint64_t stream = 0);

  // Uniform in [0, 1) at a resolution of 2^-32: far finer than any pixel or shutter needs,
  // exact in a double, never 1.
  constexpr double next_double() { return static_cast<double>(next_u64() >> 32) * 0x1.0p-32; }

  // Uniform in [0, bound) without modulo bias (Lemire's method on the upper 32 bits).
  constexpr std::uint32_t next_below(std::uint32_t bound) {
    std::uint64_t m = (next_u64() >> 32) * bound;
    if (static_cast<std::uint32_t>(m) < bound) {
      const std::uint32_t threshold = (0u - bound) % bound;
      while (static_cast<std::uint32_t>(m) < threshold) m = (next_u64() >> 32) * bound;
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

 private:
  std::uint64_t state_;
};

}  // namespace shutter
