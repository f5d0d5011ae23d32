#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "sampling/moving_bar.h"
#include "sampling/pattern.h"

namespace shutter {

// Integrands with exactly known integrals over the unit cube, for measuring how fast a
// pattern's estimate converges.
enum class TestIntegrand {
  StaticDisk,  // the indicator of a disk of radius 1/4 at (1/2, 1/2): a static edge
  MovingDisk,  // the same disk moving from x = 0.3 to 0.7 over t: a moving edge
};

double evaluate(TestIntegrand f, const SamplePoint& p);
double exact_integral(TestIntegrand f);  // π/16 for both: the disk never leaves the square

struct ConvergencePoint {
  std::size_t n;
  double mse;
};

struct ConvergenceCurve {
  std::vector<ConvergencePoint> points;
  double slope = 0;     // least-squares slope of log MSE against log n
  double constant = 0;  // and its intercept: MSE ≈ constant · n^slope
};

// The curve of mse(n) for n = n_min, 2 n_min, ..., n_max, with its least-squares power law.
ConvergenceCurve fit_curve(std::size_t n_min, std::size_t n_max,
                           const std::function<double(std::size_t)>& mse);

// The moving bar's MSE curve (sampling/moving_bar.h) for n = n_min, 2 n_min, ..., n_max.
ConvergenceCurve moving_bar_curve(const Pattern& pattern, const MovingBar& bar, std::size_t n_min,
                                  std::size_t n_max, int trials);

// MSE of the n-point estimate over `trials` independent pixels for n = n_min, 2 n_min, ...,
// n_max. Deterministic: the pixels' keys are fixed.
ConvergenceCurve convergence_curve(const Pattern& pattern, TestIntegrand f, std::size_t n_min,
                                   std::size_t n_max, int trials);

}  // namespace shutter
