#pragma once

#include <cstdint>

#include "core/hash.h"

namespace shutter {

// O'Neill's PCG32 (XSH-RR): small state, fast, and statistically sound, which is all a
// per-pixel sample stream needs. Constructed from a 64-bit key such as pixel_key().
class Pcg32 {
 public:
  explicit constexpr Pcg32(std::uint64_t key, std::uint64_t stream = 0)
      : state_(0), increment_((mix64(stream) << 1u) | 1u) {
    next_u32();
    state_ += key;
    next_u32();
  }

  constexpr std::uint32_t next_u32() {
    std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + increment_;
    auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in [0, 1) at a resolution of 2^-32: far finer than any pixel or shutter needs,
  // exact in a double, never 1, and one generator step per value.
  constexpr double next_double() { return next_u32() * 0x1.0p-32; }

  // Uniform in [0, bound) without modulo bias (Lemire's method).
  constexpr std::uint32_t next_below(std::uint32_t bound) {
    std::uint64_t m = static_cast<std::uint64_t>(next_u32()) * bound;
    auto low = static_cast<std::uint32_t>(m);
    if (low < bound) {
      std::uint32_t threshold = (0u - bound) % bound;
      while (low < threshold) {
        m = static_cast<std::uint64_t>(next_u32()) * bound;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

 private:
  std::uint64_t state_;
  std::uint64_t increment_;
};

}  // namespace shutter
