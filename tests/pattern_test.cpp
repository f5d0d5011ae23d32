#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "sampling/pattern_factory.h"
#include "sampling/strata.h"

namespace shutter {
namespace {

std::vector<SamplePoint> points_of(const Pattern& p, std::size_t n, std::uint64_t key) {
  std::vector<SamplePoint> out(n);
  EXPECT_EQ(p.generate(key, out), n);
  return out;
}

class EveryPattern : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(EveryPattern, PointsLieInTheUnitCube) {
  const auto [name, dims] = GetParam();
  const auto pattern = make_pattern({.name = name, .dims = dims});
  for (std::size_t n : {1u, 7u, 16u, 64u, 100u}) {
    for (const SamplePoint& p : points_of(*pattern, n, pixel_key(1, 2, 3, 4))) {
      EXPECT_GE(p.x, 0.0);
      EXPECT_LT(p.x, 1.0);
      EXPECT_GE(p.y, 0.0);
      EXPECT_LT(p.y, 1.0);
      EXPECT_GE(p.t, 0.0);
      EXPECT_LT(p.t, 1.0);
      if (dims == 2) EXPECT_EQ(p.t, 0.0);
    }
  }
}

TEST_P(EveryPattern, SameKeyGivesSamePointsAndNeighboursDiffer) {
  const auto [name, dims] = GetParam();
  const auto pattern = make_pattern({.name = name, .dims = dims});
  const auto a = points_of(*pattern, 64, pixel_key(7, 0, 10, 10));
  EXPECT_EQ(a, points_of(*pattern, 64, pixel_key(7, 0, 10, 10)));
  for (auto key : {pixel_key(7, 0, 11, 10), pixel_key(7, 0, 10, 11), pixel_key(7, 1, 10, 10),
                   pixel_key(8, 0, 10, 10)}) {
    const auto b = points_of(*pattern, 64, key);
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i) same += a[i] == b[i];
    EXPECT_EQ(same, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Patterns, EveryPattern,
                         ::testing::Combine(::testing::Values("random", "jittered"),
                                            ::testing::Values(2, 3)));

TEST(Strata, FactorsCloseToACube) {
  auto s = balanced_strata(64, 3);
  EXPECT_EQ(s.nx * 100 + s.ny * 10 + s.nt, 444u);
  s = balanced_strata(16, 3);
  EXPECT_EQ(s.nx * 100 + s.ny * 10 + s.nt, 224u);
  s = balanced_strata(16, 2);
  EXPECT_EQ(s.nx * 10 + s.ny, 44u);
  s = balanced_strata(8, 2);
  EXPECT_EQ(s.nx * 10 + s.ny, 42u);
  EXPECT_EQ(balanced_strata(60, 3).count(), 60u);
  EXPECT_EQ(balanced_strata(1, 3).count(), 1u);
}

// Jittered puts exactly one point in each stratum of its grid, in 2D and in 3D.
TEST(Jittered, OnePointPerStratum) {
  for (int dims : {2, 3}) {
    const auto pattern = make_pattern({.name = "jittered", .dims = dims});
    for (std::size_t n : {16u, 27u, 64u, 60u}) {
      const Strata s = balanced_strata(n, dims);
      std::set<std::size_t> cells;
      for (const SamplePoint& p : points_of(*pattern, n, pixel_key(3, 0, 0, 0))) {
        const auto ix = static_cast<std::size_t>(p.x * s.nx);
        const auto iy = static_cast<std::size_t>(p.y * s.ny);
        const auto it = static_cast<std::size_t>(p.t * s.nt);
        cells.insert((it * s.ny + iy) * s.nx + ix);
      }
      EXPECT_EQ(cells.size(), n) << "dims " << dims << " n " << n;
    }
  }
}

// Random points are not stratified: over many pixels some stratum of a 4x4 grid is empty.
TEST(Random, IsNotStratified) {
  const auto pattern = make_pattern({.name = "random", .dims = 2});
  int unstratified = 0;
  for (int pixel = 0; pixel < 20; ++pixel) {
    std::set<int> cells;
    for (const SamplePoint& p : points_of(*pattern, 16, pixel_key(0, 0, pixel, 0))) {
      cells.insert(static_cast<int>(p.x * 4) * 4 + static_cast<int>(p.y * 4));
    }
    unstratified += cells.size() < 16;
  }
  EXPECT_GE(unstratified, 19);
}

TEST(PatternFactory, UnknownNameListsTheChoices) {
  try {
    make_pattern({.name = "bogus"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("jittered"), std::string::npos);
  }
}

}  // namespace
}  // namespace shutter
