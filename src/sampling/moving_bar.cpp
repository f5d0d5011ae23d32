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

// The density of u = x·c + y·s for (x, y) uniform in the unit square: a trapezoid over
// [low, high], the convolution of two uniform densities of widths |c| and |s|.
struct SliceDensity {
  double low, high;
  double a, b;  // a ≤ b, the two widths
  double operator()(double u) const {
    const double t = u - low;
    if (t <= 0 || t >= a + b) return 0;
    if (a <= 0) return 1 / b;
    if (t < a) return t / (a * b);
    if (t <= b) return 1 / b;
    return (a + b - t) / (a * b);
  }
};

SliceDensity slice_density(double c, double s) {
  return {.low = std::min(0.0, c) + std::min(0.0, s),
          .high = std::max(0.0, c) + std::max(0.0, s),
          .a = std::min(std::abs(c), std::abs(s)),
          .b = std::max(std::abs(c), std::abs(s))};
}

// For one point at u along the normal, the fraction of the shutter a bar starting at `start`
// covers it. Made once per trial, so that what it divides by is divided by once.
//   - One bar covers the point from when its far edge reaches it until its near edge leaves.
//   - Bars repeating every period cover it while (u - start - speed·t) modulo the period is
//     under the width, and the measure of {z in [0, x] : frac(z) < d} is
//     floor(x)·d + min(frac(x), d), so whatever the speed, it is two evaluations of that.
class CoveredTime {
 public:
  CoveredTime(const MovingBar& bar, double start)
      : bar_(bar),
        start_(start),
        per_speed_(bar.speed > 0 ? 1 / bar.speed : 0),
        per_period_(bar.period > 0 ? 1 / bar.period : 0),
        duty_(bar.width * per_period_),
        periods_(bar.speed * per_period_),
        per_periods_(periods_ > 0 ? 1 / periods_ : 0) {}

  double operator()(double u) const { return bar_.period > 0 ? repeated(u) : one_bar(u); }
  double per_period() const { return per_period_; }  // 0 for one bar

 private:
  double one_bar(double u) const {
    if (bar_.speed == 0) return u >= start_ && u <= start_ + bar_.width ? 1 : 0;
    const double enter = (u - start_ - bar_.width) * per_speed_, leave = (u - start_) * per_speed_;
    return std::max(0.0, std::min(1.0, leave) - std::max(0.0, enter));
  }
  double repeated(double u) const {
    const double z = (u - start_) * per_period_;
    if (bar_.speed == 0) return z - std::floor(z) <= duty_ ? 1 : 0;
    auto covered_below = [this](double x) {
      const double whole = std::floor(x);
      return whole * duty_ + std::min(x - whole, duty_);
    };
    return (covered_below(z) - covered_below(z - periods_)) * per_periods_;
  }

  const MovingBar& bar_;
  double start_, per_speed_, per_period_, duty_, periods_, per_periods_;
};

// Where along the normal, within [low, high], the covered time has a kink for the bar edge at
// `edge` (its start, or past it by the width, the speed or both): there, or at every period
// from there for repeated bars.
void add_kinks(const MovingBar& bar, double per_period, double edge, double low, double high,
               std::vector<double>& kinks) {
  if (bar.period <= 0) {
    kinks.push_back(edge);
    return;
  }
  for (double k = std::ceil((low - edge) * per_period); edge + k * bar.period <= high; ++k) {
    kinks.push_back(edge + k * bar.period);
  }
}

// The angle of the bar's motion from `draw` in [0, 1): within [angle_min, angle_max] of an axis,
// in the quadrant draw picks, mirrored in odd quadrants so that the full range is 2π·draw.
double draw_angle(const MovingBar& bar, double draw) {
  const double quadrant = std::floor(4 * draw), within = 4 * draw - quadrant;
  const bool odd = static_cast<int>(quadrant) % 2 == 1;
  const double theta =
      bar.angle_min + (odd ? 1 - within : within) * (bar.angle_max - bar.angle_min);
  return quadrant * 0.5 * std::numbers::pi + (odd ? 0.5 * std::numbers::pi - theta : theta);
}

// The trial's own bar: the bar itself, or one drawn within its spreads.
MovingBar own_bar(const MovingBar& bar, SplitMix64& rng) {
  MovingBar own{.speed = bar.speed, .width = bar.width, .period = bar.period};
  if (bar.size_spread == 0 && bar.speed_spread == 0) return own;
  auto within = [&](double v, double spread) {
    return v * std::exp2(spread * (rng.next_double() - 0.5));
  };
  own.width = within(bar.width, bar.size_spread);
  if (bar.period > 0) {
    own.period = own.width * within(bar.period / bar.width, bar.size_spread);
    own.speed = own.period * within(bar.speed / bar.period, bar.speed_spread);
  } else {
    own.speed = within(bar.speed, bar.speed_spread);
  }
  return own;
}

// The exact value of the trial's bar over the unit cube, given the density of its normal's
// coordinate.
double exact_value(const MovingBar& bar, const SliceDensity& density, double start) {
  const double low = density.low, high = density.high;
  // Both factors are piecewise linear in u, so between their kinks the product is quadratic
  // and two-point Gauss–Legendre integrates it exactly; its nodes lie inside each piece, so a
  // still bar's jumps at the kinks do not matter. The kinks' scratch is the thread's: this
  // calls nothing that comes back here.
  thread_local std::vector<double> kinks;
  kinks.assign({low, high, low + density.a, low + density.b});
  const CoveredTime covered(bar, start);
  const double w = bar.width, v = bar.speed;
  for (const double offset : {0.0, w, v, w + v}) {
    add_kinks(bar, covered.per_period(), start + offset, low, high, kinks);
  }
  for (double& k : kinks) k = std::clamp(k, low, high);
  std::sort(kinks.begin(), kinks.end());
  const double node = 0.5 / std::numbers::sqrt3;
  double exact = 0;
  for (std::size_t i = 0; i + 1 < kinks.size(); ++i) {
    const double from = kinks[i], to = kinks[i + 1];
    if (to <= from) continue;
    const double mid = 0.5 * (from + to), length = to - from;
    for (const double u : {mid - node * length, mid + node * length}) {
      exact += 0.5 * length * covered(u) * density(u);
    }
  }
  return exact;
}

}  // namespace

BarTrial draw_bar(const MovingBar& bar, std::uint64_t key) {
  SplitMix64 rng(key, 0xba7);
  const double angle = draw_angle(bar, rng.next_double());
  const double c = std::cos(angle), s = std::sin(angle);
  const MovingBar own = own_bar(bar, rng);
  const SliceDensity density = slice_density(c, s);
  // Starts from which the bar meets the domain at some time in the shutter; a repeated bar's
  // start matters only up to its period.
  const double first = density.low - own.width - own.speed, last = density.high;
  const double start =
      own.period > 0 ? own.period * rng.next_double() : first + (last - first) * rng.next_double();
  return {own, c, s, start, exact_value(own, density, start)};
}

PixelMotion bar_motion(const BarTrial& trial) {
  const MovingBar& bar = trial.bar;
  if (bar.speed == 0) return {};
  return {.slowest = bar.speed,
          .fastest = bar.speed,
          .heading_x = std::abs(trial.cos_angle),
          .heading_y = std::abs(trial.sin_angle),
          .heading_known = true,
          .bar_width = bar.width,
          .bar_period = bar.period};
}

std::size_t points_seeing(const BarTrial& trial, std::span<const SamplePoint> points) {
  const MovingBar& bar = trial.bar;
  const double c = trial.cos_angle, s = trial.sin_angle, v = bar.speed, start = trial.start;
  std::size_t seen = 0;
  if (bar.period > 0) {
    // By the period's inverse: a judgement's cost is mostly this loop, and a division in it.
    const double period = bar.period, per_period = 1 / bar.period;
    for (const SamplePoint& p : points) {
      const double into = p.x * c + p.y * s - v * p.t - start;
      seen += into - period * std::floor(into * per_period) <= bar.width;
    }
  } else {
    for (const SamplePoint& p : points) {
      const double u = p.x * c + p.y * s - v * p.t;
      seen += u >= start && u <= start + bar.width;
    }
  }
  return seen;
}

std::vector<BarTrial> draw_bars(const MovingBar& bar, int count, int first) {
  std::vector<BarTrial> drawn;
  for (int k = first; k < first + count; ++k) {
    drawn.push_back(draw_bar(bar, pixel_key(2025, 1, k, 0)));
  }
  return drawn;
}

namespace {

// The key of pixel k of the fixed sequence every judgement draws its points for.
std::uint64_t trial_key(std::size_t k, std::size_t n) {
  return pixel_key(2024, 1, static_cast<int>(k), static_cast<int>(n));
}

// The points of `count` pixels from `first` of a pattern that does not follow the motion, as a
// packet's pixels come.
void generate_fixed(const Pattern& pattern, std::size_t n, std::size_t first, std::size_t count,
                    std::span<SamplePoint> out, std::span<std::size_t> placed) {
  std::vector<std::uint64_t> keys(count);
  for (std::size_t k = 0; k < count; ++k) keys[k] = trial_key(first + k, n);
  pattern.generate_pixels(keys, out.first(count * n), placed.first(count));
}

double squared_error(const BarTrial& trial, std::span<const SamplePoint> points) {
  const auto placed = static_cast<double>(points.size());
  const double error =
      static_cast<double>(points_seeing(trial, points)) / (placed > 0 ? placed : 1) - trial.exact;
  return error * error;
}

}  // namespace

std::vector<double> moving_bar_squared_errors(const Pattern& pattern,
                                              std::span<const BarTrial> trials, std::size_t n,
                                              std::size_t first) {
  // Points that do not follow the motion come a batch of trials at once, at most about 2^16
  // points a batch. The scratch is this call's own, not a thread's: asking a pattern for a
  // moving pixel's points may measure a model cell of its own (sampling/model_verdicts.h),
  // which comes back here on the same thread meanwhile.
  if (trials.empty()) return {};
  const bool fixed = !pattern.traits().follows_motion;
  const std::size_t batch =
      fixed ? std::clamp<std::size_t>((1 << 16) / std::max<std::size_t>(n, 1), 1, trials.size())
            : 1;
  std::vector<SamplePoint> points(batch * n);
  std::vector<std::size_t> placed(batch);
  std::vector<double> squared;
  for (std::size_t from = 0; from < trials.size(); from += batch) {
    const std::size_t count = std::min(batch, trials.size() - from);
    if (fixed) {
      generate_fixed(pattern, n, first + from, count, points, placed);
    } else {
      const std::uint64_t key = trial_key(first + from, n);
      pattern.generate_moving_pixels({&key, 1}, bar_motion(trials[from]), points, placed);
    }
    for (std::size_t k = 0; k < count; ++k) {
      squared.push_back(squared_error(trials[from + k], {points.data() + k * n, placed[k]}));
    }
  }
  return squared;
}

TrialPoints fixed_trial_points(const Pattern& pattern, std::size_t n, std::size_t count) {
  TrialPoints drawn{.n = n,
                    .points = decltype(TrialPoints::points)(count * n),
                    .placed = decltype(TrialPoints::placed)(count)};
  generate_fixed(pattern, n, 0, count, drawn.points, drawn.placed);
  return drawn;
}

std::vector<double> moving_bar_squared_errors(const TrialPoints& points,
                                              std::span<const BarTrial> trials, std::size_t first) {
  std::vector<double> squared(trials.size());
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const std::size_t pixel = first + k;
    squared[k] =
        squared_error(trials[k], {points.points.data() + pixel * points.n, points.placed[pixel]});
  }
  return squared;
}

double moving_bar_mse(const Pattern& pattern, std::span<const BarTrial> trials, std::size_t n) {
  double sum = 0;
  for (const double e : moving_bar_squared_errors(pattern, trials, n)) sum += e;
  return sum / static_cast<double>(trials.size());
}

double moving_bar_mse(const Pattern& pattern, const MovingBar& bar, std::size_t n, int trials) {
  return moving_bar_mse(pattern, draw_bars(bar, trials), n);
}

}  // namespace shutter
