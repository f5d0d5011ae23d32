#include "sampling/moving_bar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/hash.h"
#include "core/split_mix64.h"

namespace shutter {

namespace {

// The distribution of u = x·c + y·s for (x, y) uniform in the unit square: its density is a
// trapezoid over [low, high], the convolution of two uniform densities of widths |c| and |s|.
// What a bar covers of the square is a difference of its distribution function G, and what a
// moving bar covers on average over the shutter a difference of G's integral H; each in closed
// form, piece by piece, so that neither loses digits when one width is near 0.
struct SliceDistribution {
  double low, high;
  double a, b;  // a ≤ b, the two widths; b > 0
  double cdf(double u) const {
    const double q = u - low, r = high - u;
    if (q <= 0) return 0;
    if (r <= 0) return 1;
    if (q < a) return q * q / (2 * a * b);
    if (r < a) return 1 - r * r / (2 * a * b);
    return (q - 0.5 * a) / b;
  }
  double cdf_integral(double u) const {  // from -∞
    const double q = u - low, r = high - u;
    if (q <= 0) return 0;
    if (r <= 0) return q - 0.5 * (a + b);
    if (q < a) return q * q * q / (6 * a * b);
    if (r < a) return 0.5 * (a + b) - r + r * r * r / (6 * a * b);
    return (a * a / 3 + q * (q - a)) / (2 * b);
  }
};

SliceDistribution slice_distribution(double c, double s) {
  return {.low = std::min(0.0, c) + std::min(0.0, s),
          .high = std::max(0.0, c) + std::max(0.0, s),
          .a = std::min(std::abs(c), std::abs(s)),
          .b = std::max(std::abs(c), std::abs(s))};
}

// f(x + width) − f(x) summed over the near edges x of the bars that can meet the square: the
// one at `near`, or for repeated bars those every period from there whose far edge passes the
// low side and whose near edge is before the high side. `past` is the index (from the bar at
// `near`) of the first repeated bar at or past the high side, 0 for one bar.
template <class F>
double over_bars(const MovingBar& bar, const SliceDistribution& slice, double near, F f,
                 double& past) {
  const double w = bar.width, p = bar.period;
  if (p <= 0) {
    past = 0;
    return f(near + w) - f(near);
  }
  past = std::ceil((slice.high - near) / p);
  double sum = 0;
  for (double k = std::ceil((slice.low - w - near) / p); k < past; ++k) {
    const double x = near + k * p;
    sum += f(x + w) - f(x);
  }
  return sum;
}

// Whether the bar moves so little that it counts as still: the difference quotient below
// rounds E, which grows with the bar's reach from the square (once per bar that can meet it),
// to about eps·E, and divides that by v; standing still is off by at most v·√2 (v times the
// density's peak), the smaller below about sqrt(eps·E).
bool barely_moving(const MovingBar& bar, double start) {
  const double bars = bar.period > 0 ? 2 + (2 * std::numbers::sqrt2 + bar.width) / bar.period : 1;
  const double reach = bar.width + bar.speed + std::abs(start) + 3;
  return bar.speed * bar.speed < 8 * std::numeric_limits<double>::epsilon() * reach * bars;
}

// The exact value of the trial's bar over the unit cube: the mean over the shutter of what it
// covers of the square. A still bar covers a difference of G. One moving from s to s + v covers
// on average (E(s + v) − E(s)) / v, E(σ) = H(σ + w) − H(σ) being the integral over σ of the
// cover G(σ + w) − G(σ). Repeated bars sum their E, where each bar wholly past the high side
// adds w: so the sum stops there and counts only the bars that cross it during the shutter,
// and its cost does not grow with the speed. Bars repeating closer than their width cover all.
double exact_value(const MovingBar& bar, const SliceDistribution& slice, double start) {
  if (bar.period > 0 && bar.period <= bar.width) return 1;
  const auto cover = [&](double u) { return slice.cdf(u); };
  const auto cover_integral = [&](double u) { return slice.cdf_integral(u); };
  double past_before = 0, past_after = 0;
  if (bar.speed == 0 || barely_moving(bar, start)) {
    return over_bars(bar, slice, start, cover, past_before);
  }
  const double before = over_bars(bar, slice, start, cover_integral, past_before);
  const double after = over_bars(bar, slice, start + bar.speed, cover_integral, past_after);
  return (after - before - bar.width * (past_after - past_before)) / bar.speed;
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
MovingBar own_bar(const MovingBar& bar, const TrialDraw& draw) {
  MovingBar own{.speed = bar.speed, .width = bar.width, .period = bar.period};
  if (bar.size_spread == 0 && bar.speed_spread == 0) return own;
  own.width = bar.width * draw.width_scale;
  if (bar.period > 0) {
    own.period = own.width * (bar.period / bar.width * draw.shape_scale);
    own.speed = own.period * (bar.speed / bar.period * draw.speed_scale);
  } else {
    own.speed = bar.speed * draw.speed_scale;
  }
  return own;
}

}  // namespace

TrialDraw draw_trial(const MovingBar& bar, std::uint64_t key) {
  SplitMix64 rng(key, 0xba7);
  const double angle = draw_angle(bar, rng.next_double());
  TrialDraw draw{.cos_angle = std::cos(angle), .sin_angle = std::sin(angle)};
  if (bar.size_spread != 0 || bar.speed_spread != 0) {
    auto scale = [&](double spread) { return std::exp2(spread * (rng.next_double() - 0.5)); };
    draw.width_scale = scale(bar.size_spread);
    // A repeated bar scales its period's ratio to its width; one bar draws no such ratio.
    if (bar.period > 0) draw.shape_scale = scale(bar.size_spread);
    draw.speed_scale = scale(bar.speed_spread);
  }
  draw.start = rng.next_double();
  return draw;
}

BarTrial draw_bar(const MovingBar& bar, const TrialDraw& draw) {
  const double c = draw.cos_angle, s = draw.sin_angle;
  const MovingBar own = own_bar(bar, draw);
  const SliceDistribution slice = slice_distribution(c, s);
  // Starts from which the bar meets the domain at some time in the shutter; a repeated bar's
  // start matters only up to its period.
  const double first = slice.low - own.width - own.speed, last = slice.high;
  const double start =
      own.period > 0 ? own.period * draw.start : first + (last - first) * draw.start;
  return {own, c, s, start, exact_value(own, slice, start)};
}

BarTrial draw_bar(const MovingBar& bar, std::uint64_t key) {
  return draw_bar(bar, draw_trial(bar, key));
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

std::vector<TrialDraw> draw_trials(const MovingBar& bar, int count, int first) {
  std::vector<TrialDraw> drawn;
  drawn.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int k = first; k < first + count; ++k) {
    drawn.push_back(draw_trial(bar, pixel_key(2025, 1, k, 0)));
  }
  return drawn;
}

std::vector<BarTrial> draw_bars(const MovingBar& bar, std::span<const TrialDraw> draws) {
  std::vector<BarTrial> drawn;
  drawn.reserve(draws.size());
  for (const TrialDraw& draw : draws) drawn.push_back(draw_bar(bar, draw));
  return drawn;
}

std::vector<BarTrial> draw_bars(const MovingBar& bar, int count, int first) {
  return draw_bars(bar, draw_trials(bar, count, first));
}

namespace {

// The key of pixel k of the fixed sequence every judgement draws its points for.
std::uint64_t trial_key(std::size_t k, std::size_t n) {
  return pixel_key(2024, 1, static_cast<int>(k), static_cast<int>(n));
}

}  // namespace

void fixed_pixel_points(const Pattern& pattern, std::size_t n, std::size_t first, std::size_t count,
                        std::span<SamplePoint> out, std::span<std::size_t> placed) {
  std::vector<std::uint64_t> keys(count);
  for (std::size_t k = 0; k < count; ++k) keys[k] = trial_key(first + k, n);
  pattern.generate_pixels(keys, out.first(count * n), placed.first(count));
}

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
      fixed_pixel_points(pattern, n, first + from, count, points, placed);
    } else {
      const std::uint64_t key = trial_key(first + from, n);
      pattern.generate_moving_pixels({&key, 1}, bar_motion(trials[from]), points, placed);
    }
    for (std::size_t k = 0; k < count; ++k) {
      const auto seen = points_seeing(trials[from + k], {points.data() + k * n, placed[k]});
      squared.push_back(
          trial_squared_error(static_cast<double>(seen), placed[k], trials[from + k].exact));
    }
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
