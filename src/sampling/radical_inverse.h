#pragma once

#include <cstdint>

namespace shutter {

// The lecture's g_b(n): the digits of n in base b mirrored about the radix point.
double radical_inverse(unsigned base, std::uint64_t n);

// Byte swap (one instruction) then the bits within each byte.
constexpr std::uint32_t reverse_bits(std::uint32_t x) {
  x = __builtin_bswap32(x);
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  return ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
}

// Larcher–Pillichshammer: g_2 with XOR in place of addition. Output digit k is the XOR of input
// digits k and above (the all-ones upper-triangular generator matrix over GF(2)).
constexpr std::uint32_t larcher_pillichshammer_bits(std::uint32_t n) {
  n ^= n >> 1;
  n ^= n >> 2;
  n ^= n >> 4;
  n ^= n >> 8;
  n ^= n >> 16;
  return reverse_bits(n);
}

// A 32-bit fraction as a double in [0, 1).
constexpr double unit_from_bits(std::uint32_t bits) {
  return bits * 0x1.0p-32;
}

}  // namespace shutter
