#include "sampling/moving_bar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/hash.h"
#include "core/split_mix64.h"

namespace shutter {

namespace {

// The density of u = x·c + y·s for (x, y) uniform in the unit square: a trapezoid, the
// convolution of two uniform densities of widths |c| and |s|, from `low`.
struct SliceDensity {
  double low, a, b;  // a ≤ b, the two widths
  double operator()(double u) const {
    const double t = u - low;
    if (t <= 0 || t >= a + b) return 0;
    if (a <= 0) return 1 / b;
    if (t < a) return t / (a * b);
    if (t <= b) return 1 / b;
    return (a + b - t) / (a * b);
  }
};

// For one point at u along the normal, the fraction of the shutter the bar covers it.
double time_covered(const MovingBar& bar, double start, double u) {
  if (bar.speed == 0) return u >= start && u <= start + bar.width ? 1 : 0;
  const double enter = (u - start - bar.width) / bar.speed, leave = (u - start) / bar.speed;
  return std::max(0.0, std::min(1.0, leave) - std::max(0.0, enter));
}

}  // namespace

BarTrial draw_bar(const MovingBar& bar, std::uint64_t key) {
  SplitMix64 rng(key, 0xba7);
  const double angle = 2 * std::numbers::pi * rng.next_double();
  const double c = std::cos(angle), s = std::sin(angle);
  const double low = std::min(0.0, c) + std::min(0.0, s),
               high = std::max(0.0, c) + std::max(0.0, s);
  // Starts from which the bar meets the domain at some time in the shutter.
  const double first = low - bar.width - bar.speed, last = high;
  BarTrial trial{c, s, first + (last - first) * rng.next_double(), 0};
  const SliceDensity density{low, std::min(std::abs(c), std::abs(s)),
                             std::max(std::abs(c), std::abs(s))};
  // Both factors are piecewise linear in u, so between their kinks the product is quadratic
  // and two-point Gauss–Legendre integrates it exactly; its nodes lie inside each piece, so a
  // still bar's jumps at the kinks do not matter.
  const double start = trial.start, w = bar.width, v = bar.speed;
  std::array<double, 8> kinks{low,   high,      low + density.a, low + density.b,
                              start, start + w, start + v,       start + w + v};
  for (double& k : kinks) k = std::clamp(k, low, high);
  std::sort(kinks.begin(), kinks.end());
  const double node = 0.5 / std::numbers::sqrt3;
  for (std::size_t i = 0; i + 1 < kinks.size(); ++i) {
    const double from = kinks[i], to = kinks[i + 1];
    if (to <= from) continue;
    const double mid = 0.5 * (from + to), length = to - from;
    for (const double u : {mid - node * length, mid + node * length}) {
      trial.exact += 0.5 * length * time_covered(bar, start, u) * density(u);
    }
  }
  return trial;
}

PixelMotion bar_motion(const MovingBar& bar, const BarTrial& trial) {
  if (bar.speed == 0) return {};
  return {.slowest = bar.speed,
          .fastest = bar.speed,
          .heading_x = std::abs(trial.cos_angle),
          .heading_y = std::abs(trial.sin_angle)};
}

double bar_value(const MovingBar& bar, const BarTrial& trial, const SamplePoint& p) {
  const double u = p.x * trial.cos_angle + p.y * trial.sin_angle - bar.speed * p.t;
  return u >= trial.start && u <= trial.start + bar.width ? 1 : 0;
}

std::vector<BarTrial> draw_bars(const MovingBar& bar, int trials) {
  std::vector<BarTrial> drawn;
  for (int k = 0; k < trials; ++k) drawn.push_back(draw_bar(bar, pixel_key(2025, 1, k, 0)));
  return drawn;
}

double moving_bar_mse(const Pattern& pattern, const MovingBar& bar,
                      std::span<const BarTrial> trials, std::size_t n) {
  // Per thread, as the patterns' own scratch: no allocation per call once a size is seen.
  thread_local std::vector<SamplePoint> points;
  points.resize(n);
  double sum = 0;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const PixelMotion motion = bar_motion(bar, trials[k]);
    const std::uint64_t key = pixel_key(2024, 1, static_cast<int>(k), static_cast<int>(n));
    std::size_t placed = 0;
    pattern.generate_moving_pixels({&key, 1}, {&motion, 1}, points, {&placed, 1});
    double estimate = 0;
    for (std::size_t i = 0; i < placed; ++i) estimate += bar_value(bar, trials[k], points[i]);
    const double error = estimate / static_cast<double>(placed ? placed : 1) - trials[k].exact;
    sum += error * error;
  }
  return sum / static_cast<double>(trials.size());
}

double moving_bar_mse(const Pattern& pattern, const MovingBar& bar, std::size_t n, int trials) {
  return moving_bar_mse(pattern, bar, draw_bars(bar, trials), n);
}

}  // namespace shutter
