#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "sampling/draw_fields.h"
#include "sampling/sample_point.h"

namespace shutter {

// Pattern values in the lanes of vector registers: eight points at a time, for the patterns
// cheap enough that the stores are their bottleneck (written one coordinate at a time, eight
// points are 24 scalar stores), or one pixel's few values. GCC's vector extensions keep every
// operation exact or rounded once, the same bits at every vector width (core/vector_clones.h).
typedef std::uint64_t EightWords __attribute__((vector_size(64)));
typedef double EightDoubles __attribute__((vector_size(64)));
// Four lanes, for the few values of one pixel, which the compiler does not put in lanes unasked.
typedef std::uint32_t FourSlabs __attribute__((vector_size(16)));
typedef std::uint64_t FourWords __attribute__((vector_size(32)));
typedef double FourDoubles __attribute__((vector_size(32)));

inline EightWords load_eight(const std::uint64_t* words) {
  EightWords v;
  std::memcpy(&v, words, sizeof v);
  return v;
}

// field(draw, k) of each lane's draw (draw_fields.h): EightWords or FourWords.
template <class Words>
inline Words lane_fields(Words draws, int k) {
  constexpr std::uint64_t mask = (std::uint64_t{1} << field_bits) - 1;
  return (draws >> (1 + field_bits * k)) & mask;
}

// Packed slab numerators (slab_coordinates.h) below 2^52 as coordinates, by the same exact
// conversion through the mantissa of 2^52 and one multiplication: Doubles of as many lanes as
// Words.
template <class Doubles, class Words>
inline Doubles lane_coordinates(Words packed, double scale) {
  constexpr std::uint64_t two_52_bits = 0x4330000000000000ULL;
  return (std::bit_cast<Doubles>(packed | two_52_bits) - 0x1.0p52) * scale;
}

// x[i], y[i], t[i] as out[i], i < 8: six shuffles of two vectors and three full-width stores.
inline void store_eight(EightDoubles x, EightDoubles y, EightDoubles t, SamplePoint* out) {
  static_assert(sizeof(SamplePoint) == 3 * sizeof(double));
  // x0 y0 x1 y1 x2 y2 x3 y3 and x4 y4 ... x7 y7, then each t slotted in after its y.
  const EightDoubles low = __builtin_shufflevector(x, y, 0, 8, 1, 9, 2, 10, 3, 11);
  const EightDoubles high = __builtin_shufflevector(x, y, 4, 12, 5, 13, 6, 14, 7, 15);
  const EightDoubles first = __builtin_shufflevector(low, t, 0, 1, 8, 2, 3, 9, 4, 5);
  const EightDoubles middle_low = __builtin_shufflevector(low, t, 10, 6, 7, 11, 0, 0, 12, 0);
  const EightDoubles middle =
      __builtin_shufflevector(middle_low, high, 0, 1, 2, 3, 8, 9, 6, 10);
  const EightDoubles last = __builtin_shufflevector(high, t, 3, 13, 4, 5, 14, 6, 7, 15);
  double* d = &out->x;
  std::memcpy(d, &first, sizeof first);
  std::memcpy(d + 8, &middle, sizeof middle);
  std::memcpy(d + 16, &last, sizeof last);
}

}  // namespace shutter
