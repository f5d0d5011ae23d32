#include "sampling/trial_points.h"

#include <cmath>

#include "core/vector_clones.h"

namespace shutter {

namespace {

// Adds 1 to seen[k] where point j of pixel k, at x[k], y[k], t[k], sees trial k's bar, for every
// k < count: what points_seeing() asks of each point, by the same operations, in lanes. This
// file is compiled so that no a·b + c is fused, which keeps every clone's bits those of
// points_seeing(), and so that floating-point operations may not trap, without which GCC keeps
// the comparisons and the floor out of vectors (src/CMakeLists.txt).
SHUTTER_VECTOR_CLONES
void add_seeing(const BarColumns& bars, const double* __restrict x, const double* __restrict y,
                const double* __restrict t, const std::size_t* __restrict placed, std::size_t j,
                std::size_t count, double* __restrict seen) {
  const double *c = bars[BarColumns::c], *s = bars[BarColumns::s], *v = bars[BarColumns::v];
  const double *start = bars[BarColumns::start], *width = bars[BarColumns::width];
  const double *period = bars[BarColumns::period], *per_period = bars[BarColumns::per_period];
  const double* repeated = bars[BarColumns::repeated];
  for (std::size_t k = 0; k < count; ++k) {
    const double u = x[k] * c[k] + y[k] * s[k] - v[k] * t[k];
    const double into = u - start[k];
    const double in_repeated =
        into - period[k] * std::floor(into * per_period[k]) <= width[k] ? 1.0 : 0.0;
    const double in_one = u >= start[k] && u <= start[k] + width[k] ? 1.0 : 0.0;
    const double sees = repeated[k] != 0 ? in_repeated : in_one;
    seen[k] += j < placed[k] ? sees : 0.0;
  }
}

}  // namespace

TrialPoints fixed_trial_points(const Pattern& pattern, std::size_t n, std::size_t count) {
  std::vector<SamplePoint> points(count * n);
  TrialPoints drawn{.n = n,
                    .count = count,
                    .x = decltype(TrialPoints::x)(count * n),
                    .y = decltype(TrialPoints::y)(count * n),
                    .t = decltype(TrialPoints::t)(count * n),
                    .placed = decltype(TrialPoints::placed)(count)};
  fixed_pixel_points(pattern, n, 0, count, points, drawn.placed);
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      const SamplePoint& p = points[k * n + j];
      drawn.x[j * count + k] = p.x;
      drawn.y[j * count + k] = p.y;
      drawn.t[j * count + k] = p.t;
    }
  }
  return drawn;
}

BarColumns::BarColumns(std::span<const BarTrial> trials)
    : count_(trials.size()), values_(columns * count_) {
  for (std::size_t k = 0; k < count_; ++k) {
    const BarTrial& trial = trials[k];
    const bool repeats = trial.bar.period > 0;
    at(c)[k] = trial.cos_angle;
    at(s)[k] = trial.sin_angle;
    at(v)[k] = trial.bar.speed;
    at(start)[k] = trial.start;
    at(width)[k] = trial.bar.width;
    at(period)[k] = repeats ? trial.bar.period : 1;
    at(per_period)[k] = repeats ? 1 / trial.bar.period : 1;
    at(repeated)[k] = repeats ? 1 : 0;
    at(exact)[k] = trial.exact;
  }
}

std::vector<double> moving_bar_squared_errors(const TrialPoints& points, const BarColumns& bars,
                                              std::size_t first) {
  std::vector<double> seen(bars.size(), 0.0);
  for (std::size_t j = 0; j < points.n; ++j) {
    const std::size_t from = j * points.count + first;
    add_seeing(bars, points.x.data() + from, points.y.data() + from, points.t.data() + from,
               points.placed.data() + first, j, bars.size(), seen.data());
  }
  const double* exact = bars[BarColumns::exact];
  for (std::size_t k = 0; k < bars.size(); ++k) {
    seen[k] = trial_squared_error(seen[k], points.placed[first + k], exact[k]);
  }
  return seen;
}

}  // namespace shutter
