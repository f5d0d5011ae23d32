#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numeric>
#include <numbers>
#include <vector>

#include "core/hash.h"
#include "sampling/pattern_factory.h"

namespace shutter {
namespace {

// The indicator of a disk of radius 1/4 whose centre moves from x = 0.3 to 0.7 while t runs
// over the shutter: a moving edge. It stays inside the unit square, so the integral over the
// cube is the disk's area, π/16.
double moving_disk(const SamplePoint& p) {
  const double cx = 0.3 + 0.4 * p.t, dx = p.x - cx, dy = p.y - 0.5;
  return dx * dx + dy * dy < 1.0 / 16 ? 1.0 : 0.0;
}

double static_disk(const SamplePoint& p) {
  const double dx = p.x - 0.5, dy = p.y - 0.5;
  return dx * dx + dy * dy < 1.0 / 16 ? 1.0 : 0.0;
}

constexpr double disk_area = std::numbers::pi / 16;

// The mean squared error of the n-point estimate over `trials` pixels (independent keys).
double mean_squared_error(const Pattern& pattern, std::size_t n, int trials,
                          const std::function<double(const SamplePoint&)>& f) {
  std::vector<SamplePoint> points(n);
  double sum = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::size_t placed = pattern.generate(pixel_key(2024, 0, trial, static_cast<int>(n)), points);
    double estimate = 0;
    for (std::size_t i = 0; i < placed; ++i) estimate += f(points[i]);
    const double error = estimate / placed - disk_area;
    sum += error * error;
  }
  return sum / trials;
}

// The least-squares slope of log MSE against log N over N = 16, 32, ..., 4096.
double convergence_slope(const PatternSpec& spec,
                         const std::function<double(const SamplePoint&)>& f) {
  const auto pattern = make_pattern(spec);
  std::vector<double> xs, ys;
  for (std::size_t n = 16; n <= 4096; n *= 2) {
    xs.push_back(std::log(static_cast<double>(n)));
    ys.push_back(std::log(mean_squared_error(*pattern, n, 512, f)));
  }
  const double mx = std::accumulate(xs.begin(), xs.end(), 0.0) / xs.size();
  const double my = std::accumulate(ys.begin(), ys.end(), 0.0) / ys.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) * (xs[i] - mx);
  }
  return sxy / sxx;
}

struct Expectation {
  PatternSpec spec;
  bool moving;
  double slope;
};

class Convergence : public ::testing::TestWithParam<Expectation> {};

TEST_P(Convergence, MeanSquaredErrorFallsAtTheKnownRate) {
  const Expectation& e = GetParam();
  const double slope = convergence_slope(e.spec, e.moving ? moving_disk : static_disk);
  RecordProperty("slope", std::to_string(slope));
  std::printf("%s%s %dD %s: slope %.3f\n", e.spec.name.c_str(), e.spec.padded ? "+padded" : "",
              e.spec.dims, e.moving ? "moving" : "static", slope);
  EXPECT_NEAR(slope, e.slope, 0.15);
}

std::string expectation_name(const ::testing::TestParamInfo<Expectation>& info) {
  std::string s = info.param.spec.name + (info.param.spec.padded ? "_padded" : "") + "_" +
                  std::to_string(info.param.spec.dims) + "d_" +
                  (info.param.moving ? "moving" : "static");
  for (char& c : s) c = c == '-' ? '_' : c;
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Slopes, Convergence,
    ::testing::Values(Expectation{{.name = "random", .dims = 3}, true, -1.0},
                      Expectation{{.name = "n-rooks", .dims = 3}, true, -1.0},
                      Expectation{{.name = "jittered", .dims = 3}, true, -4.0 / 3},
                      Expectation{{.name = "halton", .dims = 3}, true, -4.0 / 3},
                      Expectation{{.name = "sobol", .dims = 3}, true, -4.0 / 3},
                      Expectation{{.name = "jittered", .dims = 3, .padded = true}, true, -1.0},
                      Expectation{{.name = "jittered", .dims = 2}, false, -1.5}),
    expectation_name);

}  // namespace
}  // namespace shutter
