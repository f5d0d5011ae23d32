#include "analysis/fence_analyser.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "core/luminance.h"

namespace shutter {

FenceMotion FenceTracker::add(const Image& frame) {
  const FenceWindow& w = window_;
  if (w.x0 < 0 || w.y0 < 0 || w.x1 > frame.width() || w.y1 > frame.height() || w.x0 >= w.x1 ||
      w.y0 >= w.y1) {
    throw std::invalid_argument("the fence window is empty or lies outside the frame");
  }
  std::complex<double> component = 0;
  double sum = 0;
  for (int x = w.x0; x < w.x1; ++x) {
    double column = 0;
    for (int y = w.y0; y < w.y1; ++y) column += luminance(frame.at(x, y));
    column /= (w.y1 - w.y0);
    sum += column;
    component += column * std::polar(1.0, -2 * std::numbers::pi * (x + 0.5) / w.period);
  }
  FenceMotion m;
  m.mean = sum / (w.x1 - w.x0);
  // A profile shifted by s has its component's phase turned by −2πs/P.
  const double phase = std::arg(component);
  if (previous_phase_) {
    double step = std::remainder(previous_phase_.value() - phase, 2 * std::numbers::pi);
    if (step <= -std::numbers::pi) step += 2 * std::numbers::pi;
    m.apparent_shift = step * w.period / (2 * std::numbers::pi);
  }
  if (previous_mean_) {
    m.mean_change = m.mean - *previous_mean_;
    squared_changes_ += *m.mean_change * *m.mean_change;
    ++changes_;
  }
  previous_phase_ = phase;
  previous_mean_ = m.mean;
  return m;
}

double FenceTracker::flicker() const {
  return changes_ ? std::sqrt(squared_changes_ / changes_) : 0.0;
}

}  // namespace shutter
