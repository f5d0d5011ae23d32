#include "sampling/model_verdicts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shutter {

namespace {

// The bands of the motion's angle from the x axis (a heading's |cos| and |sin| fold it into the
// first quadrant) that the model tells apart: along x within a sixteenth of a right angle, near
// x, diagonal, near y, along y. The narrow bands at the axes, because a lattice coordinate
// (Hammersley's i/n) integrates content moving along it far better than content moving a
// little across it.
constexpr double heading_bands[] = {0,
                                    std::numbers::pi / 32,
                                    std::numbers::pi / 8,
                                    3 * std::numbers::pi / 8,
                                    15 * std::numbers::pi / 32,
                                    std::numbers::pi / 2};
constexpr int bands = static_cast<int>(std::size(heading_bands)) - 1;

constexpr int none = -128;  // a still pixel's speed, one bar's period

// A model cell: the pixel's speed, bar width and bar period, each rounded to a power of
// 2^(1/8) (its exponent here), and its heading's band. Fine steps, because what the model
// finds can turn on the ratio of speed to period (a bar moving a whole period in the shutter
// leaves every point's time average the same).
struct ModelCell {
  int speed = none;   // from a quarter of a domain a shutter to 64
  int width = 0;      // from 1/8 to 2 domain widths
  int period = none;  // above the width's
  int heading = 0;    // 0: any angle; else the band from heading_bands[heading - 1]
  std::uint64_t key(std::size_t points) const;
  MovingBar bar() const;
};

constexpr int steps_per_octave = 8;
constexpr int still_below = -2 * steps_per_octave, fastest = 6 * steps_per_octave;
constexpr int narrowest = -3 * steps_per_octave, widest = steps_per_octave;
constexpr int longest_period = 6 * steps_per_octave;  // beyond 1.5 times it, one bar

int exponent_of(double v) {
  return static_cast<int>(std::lround(steps_per_octave * std::log2(v)));
}
double value_of(int exponent) {
  return std::exp2(static_cast<double>(exponent) / steps_per_octave);
}

ModelCell model_cell(const PixelMotion& motion) {
  ModelCell cell;
  if (motion.fastest > 0) {
    const int speed = exponent_of(motion.fastest);
    if (speed >= still_below) cell.speed = std::min(speed, fastest);
  }
  cell.width = std::clamp(exponent_of(motion.bar_width), narrowest, widest);
  // Bars repeat in the model only where a second one can meet the domain during the shutter
  // (its extent along any normal is at most √2): farther apart, the pixel sees one bar, and
  // the cell need not follow the spacing (a wheel's spokes far from its hub, whose spacing and
  // speed both grow with the radius, would otherwise make new cells as the wheel speeds up).
  const double reach = std::numbers::sqrt2 + motion.bar_width + motion.fastest;
  if (motion.bar_period > 0 && motion.bar_period < reach &&
      motion.bar_period < 1.5 * value_of(longest_period)) {
    cell.period = std::max(exponent_of(motion.bar_period), cell.width + 1);
  }
  if (motion.heading_known) {
    const double angle = std::atan2(motion.heading_y, motion.heading_x);
    cell.heading = 1;
    while (cell.heading < bands && angle >= heading_bands[cell.heading]) ++cell.heading;
  }
  return cell;
}

std::uint64_t ModelCell::key(std::size_t points) const {
  // Each exponent offset into a byte of its own.
  auto byte = [](int exponent) { return static_cast<std::uint64_t>(exponent - none); };
  return (points << 32) | (byte(speed) << 24) | (byte(width) << 16) | (byte(period) << 8) |
         static_cast<std::uint64_t>(heading);
}

MovingBar ModelCell::bar() const {
  MovingBar bar{.speed = speed == none ? 0.0 : value_of(speed),
                .width = value_of(width),
                .period = period == none ? 0.0 : value_of(period)};
  if (heading > 0) {
    bar.angle_min = heading_bands[heading - 1];
    bar.angle_max = heading_bands[heading];
  }
  return bar;
}

// The model's points and trials for n: enough trials for a decision at small n, fewer at large
// n so that the points judged stay at most about 2^18 a cell, and n itself at most 4096 (beyond,
// the decision at 4096).
std::size_t model_points(std::size_t n) {
  return std::min<std::size_t>(n, 4096);
}
int model_trials(std::size_t n) {
  return static_cast<int>(
      std::clamp<std::size_t>((std::size_t{1} << 18) / model_points(n), 128, 1024));
}

}  // namespace

MovingBar ModelVerdicts::model_bar(const PixelMotion& motion) {
  return model_cell(motion).bar();
}

bool ModelVerdicts::first_wins(const Pattern& first, const Pattern& second, std::size_t n,
                               const PixelMotion& motion) const {
  const ModelCell cell = model_cell(motion);
  const std::size_t points = model_points(n);
  const std::uint64_t key = cell.key(points);
  if (const auto it = verdicts_.find(key); it != verdicts_.end()) return it->second;
  // Two threads asking at once both measure, on the same fixed trials, and find the same. The
  // trials come in rounds, ending once the two estimates' paired difference in squared error is
  // three standard errors from 0: a clear cell costs two rounds, a close one all its trials (where
  // either choice is about as good).
  const MovingBar bar = cell.bar();
  constexpr int round = 128;
  const int trials = model_trials(n);
  double sum = 0, squares = 0;
  for (int judged = 0; judged < trials;) {
    const int count = std::min(round, trials - judged);
    const auto bars = draw_bars(bar, count, judged);
    const auto a = moving_bar_squared_errors(first, bar, bars, points, judged);
    const auto b = moving_bar_squared_errors(second, bar, bars, points, judged);
    for (int k = 0; k < count; ++k) {
      const double d = a[k] - b[k];
      sum += d;
      squares += d * d;
    }
    judged += count;
    const double mean = sum / judged, variance = squares / judged - mean * mean;
    if (judged >= 2 * round && mean * mean * judged > 9 * variance) break;
  }
  const bool wins = sum <= 0;
  verdicts_.emplace(key, wins);
  return wins;
}

}  // namespace shutter
