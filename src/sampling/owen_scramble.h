#pragma once

#include <cstdint>

#include "sampling/radical_inverse.h"

namespace shutter {

// Burley's hash-based Owen scrambling of a 32-bit fraction: a Laine–Karras permutation of the
// bit-reversed value (so each bit is flipped depending only on the bits above it), reversed
// back. Nested, so any set that fills the 2^k equal intervals of [0, 1) still fills them.
constexpr std::uint32_t owen_scramble(std::uint32_t bits, std::uint32_t seed) {
  std::uint32_t x = reverse_bits(bits) + seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverse_bits(x);
}

}  // namespace shutter
