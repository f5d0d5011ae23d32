#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "sampling/draw_fields.h"

namespace shutter {

// A slab index and a 21-bit place within the slab packed as one integer, slab·2^21 + place: the
// numerator of the coordinate (slab + place·2^-21)/n over 2^21·n. Converted by slab_coordinate,
// it costs one exact conversion and one multiplication where (slab + unit_of(place))/n costs two
// conversions, an addition and a multiplication, and gives the same bits: 2^-21/n is 1/n
// rounded, times a power of two, and the numerator is exact either way.
constexpr std::uint64_t slab_place(std::uint64_t slab, std::uint32_t place) {
  return slab << field_bits | place;
}

constexpr double slab_scale(std::size_t n) {
  return 0x1.0p-21 / static_cast<double>(n);
}

// A packed slab and place (below 2^52, as any slab count a pixel can hold keeps it) as its
// coordinate in [0, 1). Writing the integer into the mantissa of 2^52 and subtracting 2^52
// converts it exactly and branch-free in a loop the compiler vectorises, where x86-64 before
// AVX-512 has no vector conversion of 64-bit integers. The product stays below 1: the largest,
// (2^21·n - 1)·2^-21/n, is 2^-21/n short of 1, far more than rounding the scale can add.
inline double slab_coordinate(std::uint64_t packed, double scale) {
  constexpr std::uint64_t two_52_bits = 0x4330000000000000ULL;
  return (std::bit_cast<double>(packed | two_52_bits) - 0x1.0p52) * scale;
}

// A uniformly random permutation of 0..n-1 into out (n = draws.size() = out.size()), taking
// field `k` of each draw; rng supplies the rare replacement of a rejected field. Inside-out
// Fisher–Yates, so out needs no 0..n-1 written first.
inline void random_permutation(std::span<const std::uint64_t> draws, int k, SplitMix64& rng,
                               std::span<std::uint32_t> out) {
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const std::uint32_t j = field_below(field(draws[i], k), static_cast<std::uint32_t>(i + 1), rng);
    out[i] = out[j];
    out[j] = static_cast<std::uint32_t>(i);
  }
}

// A uniformly random permutation of 0..n-1 from rng's next draws, for the precomputed pools,
// where a permutation's allocations do not matter.
inline std::vector<std::uint32_t> random_permutation(std::size_t n, SplitMix64& rng) {
  std::vector<std::uint64_t> draws(n);
  rng.fill(draws);
  std::vector<std::uint32_t> permutation(n);
  random_permutation(draws, 0, rng, permutation);
  return permutation;
}

}  // namespace shutter
