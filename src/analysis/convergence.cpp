#include "analysis/convergence.h"

#include <cmath>
#include <numbers>

#include "core/hash.h"

namespace shutter {

double evaluate(TestIntegrand f, const SamplePoint& p) {
  const double cx = f == TestIntegrand::MovingDisk ? 0.3 + 0.4 * p.t : 0.5;
  const double dx = p.x - cx, dy = p.y - 0.5;
  return dx * dx + dy * dy < 1.0 / 16 ? 1.0 : 0.0;
}

double exact_integral(TestIntegrand) {
  return std::numbers::pi / 16;
}

ConvergenceCurve fit_curve(std::size_t n_min, std::size_t n_max,
                           const std::function<double(std::size_t)>& mse) {
  ConvergenceCurve curve;
  for (std::size_t n = n_min; n <= n_max; n *= 2) curve.points.push_back({n, mse(n)});
  double mx = 0, my = 0;
  for (const auto& p : curve.points) {
    mx += std::log(static_cast<double>(p.n));
    my += std::log(p.mse);
  }
  mx /= curve.points.size();
  my /= curve.points.size();
  double sxy = 0, sxx = 0;
  for (const auto& p : curve.points) {
    const double x = std::log(static_cast<double>(p.n)) - mx;
    sxy += x * (std::log(p.mse) - my);
    sxx += x * x;
  }
  curve.slope = sxx > 0 ? sxy / sxx : 0;
  curve.constant = std::exp(my - curve.slope * mx);
  return curve;
}

ConvergenceCurve convergence_curve(const Pattern& pattern, TestIntegrand f, std::size_t n_min,
                                   std::size_t n_max, int trials) {
  const double exact = exact_integral(f);
  std::vector<SamplePoint> points;
  return fit_curve(n_min, n_max, [&](std::size_t n) {
    points.resize(n);
    double sum = 0;
    for (int trial = 0; trial < trials; ++trial) {
      const std::size_t placed =
          pattern.generate(pixel_key(2024, 0, trial, static_cast<int>(n)), points);
      double estimate = 0;
      for (std::size_t i = 0; i < placed; ++i) estimate += evaluate(f, points[i]);
      const double error = estimate / static_cast<double>(placed ? placed : 1) - exact;
      sum += error * error;
    }
    return sum / trials;
  });
}

ConvergenceCurve moving_bar_curve(const Pattern& pattern, const MovingBar& bar, std::size_t n_min,
                                  std::size_t n_max, int trials) {
  return fit_curve(n_min, n_max,
                   [&](std::size_t n) { return moving_bar_mse(pattern, bar, n, trials); });
}

}  // namespace shutter
