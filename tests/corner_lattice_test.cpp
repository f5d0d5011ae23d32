#include "render/corner_lattice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace shutter {
namespace {

// The strata of 4^k equal parts of the shutter that the times of an aligned 2^k x 2^k block of
// the points born at level 0 fall in: its corners, or its centres, the block's first at (i0, j0)
// in pixels.
std::set<long> strata_of_block(const CornerLattice& lattice, bool centres, long i0, long j0,
                               int k) {
  const long size = lattice.units_per_pixel(), offset = centres ? size / 2 : 0;
  const double strata = std::pow(4.0, k);
  std::set<long> seen;
  for (long j = j0; j < j0 + (1L << k); ++j) {
    for (long i = i0; i < i0 + (1L << k); ++i) {
      const double u = lattice.at(i * size + offset, j * size + offset).u;
      EXPECT_GE(u, 0.0);
      EXPECT_LT(u, 1.0);
      seen.insert(static_cast<long>(std::floor(u * strata)));
    }
  }
  return seen;
}

// docs/adaptive.md, In space-time: neighbours on the film look at well-separated times, in
// blocks of every size, aligned anywhere on the film.
TEST(CornerLattice, EveryAlignedBlockOfALevelsPointsFillsAsManyStrataOfTheShutter) {
  const CornerLattice lattice({.max_level = 3}, /*seed=*/7, /*frame=*/12);
  for (bool centres : {false, true}) {
    for (int k = 1; k <= 7; ++k) {
      for (long block : {0L, 3L, 41L}) {
        const long i0 = block << k, j0 = (block + 5) << k;
        EXPECT_EQ(strata_of_block(lattice, centres, i0, j0, k).size(), std::size_t{1} << (2 * k))
            << (centres ? "centres" : "corners") << ", 2^" << k << " a side at block " << block;
      }
    }
  }
}

TEST(CornerLattice, ThePointsTimesDependOnSeedAndFrameOnly) {
  const AdaptiveSettings settings{.max_level = 2};
  const CornerLattice a(settings, 7, 12), b(settings, 7, 12), c(settings, 7, 13),
      d(settings, 8, 12);
  int differ_by_frame = 0, differ_by_seed = 0;
  for (long x = 0; x < 64; x += 2) {
    EXPECT_EQ(a.at(x, 6).u, b.at(x, 6).u);
    differ_by_frame += a.at(x, 6).u != c.at(x, 6).u;
    differ_by_seed += a.at(x, 6).u != d.at(x, 6).u;
  }
  EXPECT_EQ(differ_by_frame, 32);
  EXPECT_EQ(differ_by_seed, 32);
}

}  // namespace
}  // namespace shutter
