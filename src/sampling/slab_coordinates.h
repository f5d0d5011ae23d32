#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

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

// What a packed numerator is multiplied by to become a coordinate over n slabs: 2^-unit_bits/n
// (1/n rounded, then scaled exactly by the power of two), for places of unit_bits bits.
constexpr double slab_scale(std::size_t n, int unit_bits = field_bits) {
  return 1.0 / static_cast<double>(n) / static_cast<double>(std::uint64_t{1} << unit_bits);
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

}  // namespace shutter
