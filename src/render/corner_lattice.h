#pragma once

#include <cstdint>
#include <vector>

#include "render/adaptive_settings.h"
#include "render/packet_tracer.h"

namespace shutter {

// Where the corner refiner's lattice points lie on the film and when in the shutter each
// looks. The lattice has P = 2^(max_level+1) units per pixel, so every corner and centre of
// every square down to max_level is a lattice point; (X, Y) are absolute lattice coordinates,
// so a point shared by neighbouring squares, pixels and tiles is the same sample for all.
class CornerLattice {
 public:
  CornerLattice(const AdaptiveSettings& adaptive, std::uint64_t seed, std::int64_t frame);

  int units_per_pixel() const { return units_per_pixel_; }

  FilmSample at(long X, long Y) const;

  // The time of instant k of a point whose first instant is at `first`: the base-2 radical
  // inverse of k, turned by `first` (a Cranley-Patterson rotation), so that any point's first
  // 2^j instants fall one in each of 2^j equal strata of the shutter, and instant 0 is the
  // first.
  static double instant(double first, std::uint32_t k);

 private:
  // Where a scrambling's chain of hashes stands after some of a point's digits.
  struct ScrambleState {
    std::uint64_t prefix, strata;
    // Which permutation the next digit takes: the one the hash of the digits so far picks.
    unsigned permutation() const;
    // The state after that digit, permuted by `permutation`.
    ScrambleState after(unsigned permutation, unsigned digit) const;
  };
  // Its first digits are the low bits of the point's coordinates, and every point whose low
  // bits agree shares their hashes: a table holds them, a frame's lattice computing them once.
  static constexpr int table_digits = 5, table_size = 1 << (2 * table_digits);

  // Times for the points born at one level (`key_index` 2·level + kind, kind 1 for centres):
  // the Owen-scrambled base-4 radical inverse of the Morton index of (i, j). Every aligned
  // 2^k x 2^k block of such points covers 4^k equal strata of the shutter, so neighbours on
  // the film look at well-separated times, and the scrambling (random nested permutations,
  // keyed) keeps the lattice from lining up with a moving edge as a fixed rank-1 lattice does.
  double stratified_time(std::uint64_t i, std::uint64_t j, int key_index) const;
  std::vector<ScrambleState> scramble_table() const;

  int units_per_pixel_, max_level_, initial_level_;
  bool jitter_;
  std::uint64_t key_;
  // [key_index · table_size + the first digits, digit k in bits 2k and 2k+1]
  std::vector<ScrambleState> scramble_table_;
};

}  // namespace shutter
