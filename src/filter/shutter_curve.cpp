#include "filter/shutter_curve.h"

#include <algorithm>
#include <cmath>

#include "core/dcheck.h"

namespace shutter {

std::vector<CurvePoint> curve_points(const std::vector<std::array<double, 2>>& pairs) {
  std::vector<CurvePoint> points;
  for (const auto& [tau, weight] : pairs) points.push_back({tau, weight});
  return points;
}

std::optional<ShutterCurve::Problem> ShutterCurve::problem(std::span<const CurvePoint> points) {
  if (points.size() < 2) {
    return Problem{points.size(), "a shutter curve needs at least two points [tau, weight]"};
  }
  double sum = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CurvePoint& p = points[i];
    if (!std::isfinite(p.tau) || !std::isfinite(p.weight)) {
      return Problem{i, "tau and weight must be finite numbers"};
    }
    if (p.weight < 0) return Problem{i, "a weight must not be negative"};
    if (p.tau < 0 || p.tau > 1) return Problem{i, "tau must lie in [0, 1] of the open interval"};
    if (i > 0 && !(p.tau > points[i - 1].tau)) {
      return Problem{i, "tau must increase from point to point"};
    }
    sum += p.weight;
  }
  if (points.front().tau != 0) return Problem{0, "the curve must start at tau = 0"};
  if (points.back().tau != 1) return Problem{points.size() - 1, "the curve must end at tau = 1"};
  if (sum == 0) return Problem{0, "every weight is 0: the shutter never passes light"};
  return std::nullopt;
}

ShutterCurve::ShutterCurve(std::vector<CurvePoint> points) : points_(std::move(points)) {
  SHUTTER_DCHECK(!problem(points_));
  cdf_.push_back(0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const CurvePoint &a = points_[i - 1], &b = points_[i];
    total_ += 0.5 * (a.weight + b.weight) * (b.tau - a.tau);
    cdf_.push_back(total_);
  }
  for (double& c : cdf_) c /= total_;
}

bool ShutterCurve::constant() const {
  return std::ranges::all_of(
      points_, [&](const CurvePoint& p) { return p.weight == points_.front().weight; });
}

double ShutterCurve::warp(double u) const {
  // The segment whose share of the CDF holds u; segments of no weight hold none.
  const auto above = std::upper_bound(cdf_.begin() + 1, cdf_.end() - 1, u);
  const std::size_t i = static_cast<std::size_t>(above - cdf_.begin()) - 1;
  const CurvePoint &a = points_[i], &b = points_[i + 1];
  const double width = b.tau - a.tau;
  // Within it the weight is w(δ) = a.weight + slope·δ, whose integral from 0 to δ, r, gives
  // δ = 2r / (a.weight + √(a.weight² + 2·slope·r)): the root that stays finite as slope → 0.
  const double slope = (b.weight - a.weight) / width;
  const double r = (u - cdf_[i]) * total_;
  const double root = std::sqrt(std::max(0.0, a.weight * a.weight + 2 * slope * r));
  const double delta = a.weight + root > 0 ? 2 * r / (a.weight + root) : 0;
  return std::clamp(a.tau + delta, a.tau, b.tau);
}

double ShutterCurve::density(double x) const {
  if (x < 0 || x > 1) return 0;
  const auto above = std::upper_bound(points_.begin() + 1, points_.end() - 1, x,
                                      [](double v, const CurvePoint& p) { return v < p.tau; });
  const CurvePoint &a = *(above - 1), &b = *above;
  const double s = (x - a.tau) / (b.tau - a.tau);
  return (a.weight + s * (b.weight - a.weight)) / total_;
}

}  // namespace shutter
