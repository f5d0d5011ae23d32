#pragma once

#include <cstdint>

#include "core/split_mix64.h"

namespace shutter {

// Per-point randomness of the per-pixel patterns: one 64-bit draw holds three independent
// uniform 21-bit fields, so a 3D point costs one draw instead of three. 21 bits place a sample
// to 2^-21 of its pixel and shutter: finer than Embree's float rays resolve a film position
// (2^-24 of the scene's extent, thousands of pixels).
inline constexpr int field_bits = 21;

// Field k (0, 1 or 2) of a draw.
constexpr std::uint32_t field(std::uint64_t draw, int k) {
  return static_cast<std::uint32_t>(draw >> (1 + field_bits * k)) & ((1u << field_bits) - 1);
}

// A field as a value in [0, 1).
constexpr double unit_of(std::uint32_t field_value) {
  return field_value * 0x1.0p-21;
}

// A field made uniform in [0, bound) without bias (Lemire's method on 21 bits): the rare
// rejected value (probability below bound / 2^21) is replaced by fresh bits from rng, as is
// the whole field for a bound beyond 2^21.
constexpr std::uint32_t field_below(std::uint32_t field_value, std::uint32_t bound,
                                    SplitMix64& rng) {
  constexpr std::uint64_t range = 1u << field_bits;
  if (bound > range) return rng.next_below(bound);
  std::uint64_t m = std::uint64_t{field_value} * bound;
  if ((m & (range - 1)) < bound) {
    const std::uint64_t threshold = (range - bound) % bound;
    while ((m & (range - 1)) < threshold) m = (rng.next_u64() >> (64 - field_bits)) * bound;
  }
  return static_cast<std::uint32_t>(m >> field_bits);
}

}  // namespace shutter
