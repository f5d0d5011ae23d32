#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/star_discrepancy.h"
#include "sampling/low_discrepancy_patterns.h"
#include "sampling/pattern_factory.h"
#include "sampling/radical_inverse.h"

namespace shutter {
namespace {

std::vector<SamplePoint> raw(const std::string& name, int dims, std::size_t n) {
  const auto pattern = make_pattern({.name = name, .dims = dims, .randomized = false});
  std::vector<SamplePoint> out(n);
  pattern->generate(0, out);
  return out;
}

TEST(RadicalInverse, FirstValuesInBaseTwoAndThree) {
  const double base2[] = {0, .5, .25, .75, .125, .625, .375, .875};
  const double base3[] = {0, 1. / 3, 2. / 3, 1. / 9, 4. / 9, 7. / 9, 2. / 9, 5. / 9};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(radical_inverse(2, i), base2[i]) << i;
    EXPECT_EQ(radical_inverse(3, i), base3[i]) << i;
  }
  EXPECT_EQ(radical_inverse(5, 7), 2. / 5 + 1. / 25);
}

TEST(LarcherPillichshammer, FirstValues) {
  const double lp[] = {0, .5, .75, .25, .875, .375, .125, .625};
  for (std::uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(unit_from_bits(larcher_pillichshammer_bits(i)), lp[i]) << i;
  }
}

TEST(Hammersley, EqualsItsDefinitionIn2DAnd3D) {
  const std::size_t n = 100;
  const auto two = raw("hammersley", 2, n), three = raw("hammersley", 3, n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(two[i], (SamplePoint{i / 100.0, radical_inverse(2, i), 0}));
    EXPECT_EQ(three[i], (SamplePoint{i / 100.0, radical_inverse(2, i), radical_inverse(3, i)}));
  }
}

TEST(Halton, EqualsBasesTwoThreeFive) {
  const auto points = raw("halton", 3, 50);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i],
              (SamplePoint{radical_inverse(2, i), radical_inverse(3, i), radical_inverse(5, i)}));
  }
  EXPECT_EQ(points[5], (SamplePoint{0.625, 7.0 / 9, 1.0 / 25}));
}

// In natural index order (Gray-code implementations list the same points in each block of
// 2^m in another order: 0, .5, .75, .25, .375, .875, .625, .125).
TEST(Sobol, FirstPointsOfTheFirstTwoDimensions) {
  const double dim1[] = {0, .5, .75, .25, .625, .125, .375, .875};
  const auto points = raw("sobol", 3, 8);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(points[i].x, radical_inverse(2, i)) << i;
    EXPECT_EQ(points[i].y, dim1[i]) << i;
  }
}

// For N = 2^m, every elementary interval [k/2^a, (k+1)/2^a) × [l/2^b, (l+1)/2^b) with
// a + b = m holds exactly one point.
void expect_zero_m_two_net(const std::vector<SamplePoint>& points, double SamplePoint::*ax,
                           double SamplePoint::*ay, const std::string& what) {
  const std::size_t n = points.size();
  const int m = static_cast<int>(std::log2(n));
  for (int a = 0; a <= m; ++a) {
    const std::size_t cols = std::size_t{1} << a, rows = n / cols;
    std::vector<int> count(n, 0);
    for (const SamplePoint& p : points) {
      ++count[static_cast<std::size_t>(p.*ay * rows) * cols + static_cast<std::size_t>(p.*ax * cols)];
    }
    for (int c : count) ASSERT_EQ(c, 1) << what << " n " << n << " a " << a;
  }
}

TEST(Nets, HammersleyLarcherPillichshammerAndSobolAreZeroMTwoNets) {
  for (std::size_t n : {4u, 64u, 1024u}) {
    expect_zero_m_two_net(raw("hammersley", 2, n), &SamplePoint::x, &SamplePoint::y, "hammersley");
    expect_zero_m_two_net(raw("larcher-pillichshammer", 2, n), &SamplePoint::x, &SamplePoint::y,
                          "larcher-pillichshammer");
    expect_zero_m_two_net(raw("sobol", 2, n), &SamplePoint::x, &SamplePoint::y, "sobol");
  }
}

TEST(Nets, OwenScramblingKeepsTheNetProperty) {
  const auto pattern = make_pattern({.name = "sobol", .dims = 3});
  for (std::uint64_t key : {1u, 99u}) {
    std::vector<SamplePoint> points(256);
    pattern->generate(key, points);
    expect_zero_m_two_net(points, &SamplePoint::x, &SamplePoint::y, "scrambled sobol");
  }
}

// De Clerck's closed form for the 2D Hammersley set of N = 2^m points.
TEST(StarDiscrepancy, HammersleyMatchesItsClosedForm) {
  for (int m = 2; m <= 10; ++m) {
    const std::size_t n = std::size_t{1} << m;
    const double expected = m / 3.0 + 13.0 / 9 - (m % 2 ? -1.0 : 1.0) * 4.0 / (9.0 * n);
    EXPECT_NEAR(n * star_discrepancy_2d(raw("hammersley", 2, n)), expected, 1e-9) << "m " << m;
  }
}

TEST(StarDiscrepancy, KnownSmallCases) {
  const std::vector<SamplePoint> one{{0.5, 0.5, 0}};
  EXPECT_DOUBLE_EQ(star_discrepancy_2d(one), 0.75);  // the box [0,1)² without the point
  const std::vector<SamplePoint> corner{{0, 0, 0}};
  EXPECT_DOUBLE_EQ(star_discrepancy_2d(corner), 1.0);  // a tiny box holding the point
}

TEST(StarDiscrepancy, LarcherPillichshammerBeatsHammersley) {
  for (std::size_t n : {256u, 1024u}) {
    EXPECT_LT(star_discrepancy_2d(raw("larcher-pillichshammer", 2, n)),
              star_discrepancy_2d(raw("hammersley", 2, n)));
  }
}

}  // namespace
}  // namespace shutter
