#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "sampling/designed_patterns.h"
#include "sampling/pattern_factory.h"
#include "sampling/point_set_designs.h"

namespace shutter {
namespace {

double toroidal_distance(const SamplePoint& a, const SamplePoint& b, double time_scale = 1) {
  auto delta = [](double u, double v) {
    const double d = std::abs(u - v);
    return std::min(d, 1 - d);
  };
  const double dt = delta(a.t, b.t) * time_scale;
  return std::sqrt(std::pow(delta(a.x, b.x), 2) + std::pow(delta(a.y, b.y), 2) + dt * dt);
}

double min_distance(const std::vector<SamplePoint>& p, double time_scale = 1) {
  double best = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      best = std::min(best, toroidal_distance(p[i], p[j], time_scale));
    }
  }
  return best;
}

TEST(PoissonDisk, NoTwoPointsCloserThanD) {
  for (int dims : {2, 3}) {
    for (double scale : {1.0, 0.5}) {
      const std::size_t n = 256;
      const double rho = 0.7;
      const auto result = poisson_disk_dart_throwing(dims, n, rho, scale, 42, 1000 * n);
      ASSERT_EQ(result.points.size(), n) << "dims " << dims;
      const double d = rho * 2 * max_packing_radius(dims, n, scale);
      EXPECT_GE(min_distance(result.points, dims == 3 ? scale : 1), d) << "dims " << dims;
    }
  }
}

TEST(PoissonDisk, AnImpossibleDensityReportsItsShortfallQuickly) {
  const auto start = std::chrono::steady_clock::now();
  // 95% of the densest packing is beyond dart throwing (it jams near 75%).
  const auto result = poisson_disk_dart_throwing(2, 1024, 0.95, 1, 7, 200'000);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(result.points.size(), 1024u);
  EXPECT_GT(result.points.size(), 300u);
  EXPECT_EQ(result.attempts, 200'000u);
  EXPECT_LT(seconds, 5.0);
  // Through the pattern interface the shortfall is the count placed.
  PoissonDiskPattern pattern(2, 0.95, 1, Randomization::ToroidalShift);
  std::vector<SamplePoint> out(1024);
  EXPECT_LT(pattern.generate(3, out), 1024u);
}

// The relative radius ρ = d_min / (2 r_max) of a set.
double relative_radius(const std::vector<SamplePoint>& p, int dims) {
  return min_distance(p) / (2 * max_packing_radius(dims, p.size()));
}

TEST(BestCandidate, ReachesRelativeRadiusAboveTwoThirdsAndEveryPrefixStaysSpread) {
  const std::size_t n = 1024;
  const auto points = best_candidate_sequence(2, n, 10, 1);
  EXPECT_GE(relative_radius(points, 2), 0.65);
  // Every prefix: the running minimum distance against each prefix's own r_max.
  double running = 1e9;
  for (std::size_t k = 1; k < n; ++k) {
    for (std::size_t j = 0; j < k; ++j) running = std::min(running, toroidal_distance(points[k], points[j]));
    EXPECT_GE(running / (2 * max_packing_radius(2, k + 1)), 0.5) << "prefix " << k + 1;
    if (running / (2 * max_packing_radius(2, k + 1)) < 0.5) break;
  }
}

double mean_nearest_distance(const std::vector<SamplePoint>& p) {
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double best = 1e9;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j != i) best = std::min(best, toroidal_distance(p[i], p[j]));
    }
    sum += best;
  }
  return sum / p.size();
}

// More candidates per point (Mitchell's q) keep the closest pair further apart (measured for
// this seed: ρ = 0.736 at q = 20 against 0.693 at q = 1) and spread the points a little more
// evenly on average.
TEST(BestCandidate, HigherQualitySpreadsFurther) {
  const auto low = best_candidate_sequence(2, 512, 1, 3);
  const auto high = best_candidate_sequence(2, 512, 20, 3);
  EXPECT_GT(relative_radius(high, 2), relative_radius(low, 2) + 0.02);
  EXPECT_GT(mean_nearest_distance(high), mean_nearest_distance(low));
}

TEST(BestCandidate, ALongerRunExtendsAShorterOne) {
  const auto shorter = best_candidate_sequence(3, 200, 10, 5);
  const auto longer = best_candidate_sequence(3, 400, 10, 5);
  for (std::size_t i = 0; i < shorter.size(); ++i) ASSERT_EQ(shorter[i], longer[i]) << i;
}

// Reused per pixel, the designed set keeps its spacing: a toroidal shift moves it as a whole.
TEST(DesignedPatterns, PixelsGetShiftedCopiesThatKeepTheirSpacing) {
  const auto pattern = make_pattern({.name = "best-candidate", .dims = 2});
  std::vector<SamplePoint> a(256), b(256);
  pattern->generate(11, a);
  pattern->generate(12, b);
  EXPECT_NE(a, b);
  EXPECT_GE(relative_radius(a, 2), 0.65);
  EXPECT_GE(relative_radius(b, 2), 0.65);
}

}  // namespace
}  // namespace shutter
