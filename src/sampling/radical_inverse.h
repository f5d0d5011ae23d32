#pragma once

#include <cstdint>

namespace shutter {

// The lecture's g_b(n): the digits of n in base b mirrored about the radix point.
double radical_inverse(unsigned base, std::uint64_t n);

constexpr std::uint32_t reverse_bits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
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
constexpr double unit_from_bits(std::uint32_t bits) { return bits * 0x1.0p-32; }

}  // namespace shutter
