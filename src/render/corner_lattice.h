#pragma once

#include <cstdint>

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

 private:
  // Times for the points born at one level (`key_index` 2·level + kind, kind 1 for centres):
  // the Owen-scrambled base-4 radical inverse of the Morton index of (i, j). Every aligned
  // 2^k x 2^k block of such points covers 4^k equal strata of the shutter, so neighbours on
  // the film look at well-separated times, and the scrambling (random nested permutations,
  // keyed) keeps the lattice from lining up with a moving edge as a fixed rank-1 lattice does.
  double stratified_time(std::uint64_t i, std::uint64_t j, int key_index) const;

  int units_per_pixel_, max_level_, initial_level_;
  bool jitter_;
  std::uint64_t key_;
};

}  // namespace shutter
