#include "filter/shutter.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace shutter {

namespace {

constexpr double gaussian_reach = 3.0;  // truncation, in standard deviations

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Acklam's rational approximation of the normal quantile (relative error below 1.2e-9),
// polished by one Halley step against erfc.
double normal_quantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p > 1 - 0.02425) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const double e = normal_cdf(x) - p;
  const double u = e * std::sqrt(2 * M_PI) * std::exp(x * x / 2);
  return x - u / (1 + x * u / 2);
}

}  // namespace

Shutter::Shutter(double open, double close, ShutterShape shape, double ramp)
    : open_(open), close_(close), shape_(shape), ramp_(ramp) {
  if (shape == ShutterShape::Box) ramp_ = 0;
  if (shape == ShutterShape::Tent) ramp_ = 0.5;
  if (shape == ShutterShape::Trapezoid && !(ramp > 0 && ramp <= 0.5)) {
    throw InputError("--shutter-ramp must be in (0, 0.5] of the open interval");
  }
}

Shutter::Shutter(double open, double close, ShutterCurve curve)
    : open_(open), close_(close), shape_(ShutterShape::Curve), ramp_(0) {
  if (curve.constant()) {
    shape_ = ShutterShape::Box;
  } else {
    curve_ = std::move(curve);
  }
}

double Shutter::shaped_warp(double tau) const {
  if (shape_ == ShutterShape::Curve) return curve_->warp(tau);
  if (shape_ == ShutterShape::Gaussian) {
    const double lo = normal_cdf(-gaussian_reach), hi = normal_cdf(gaussian_reach);
    const double z = normal_quantile(lo + tau * (hi - lo));
    return std::clamp(0.5 + z / (2 * gaussian_reach), 0.0, 1.0);
  }
  // Trapezoid of height h = 1/(1 − a): quadratic CDF on the ramps, linear between them.
  const double a = ramp_, h = 1 / (1 - a), edge = h * a / 2;
  if (tau < edge) return std::sqrt(2 * a * tau / h);
  if (tau > 1 - edge) return 1 - std::sqrt(2 * a * (1 - tau) / h);
  return a + (tau - edge) / h;
}

double Shutter::density(double x) const {
  if (x < 0 || x > 1) return 0;
  if (shape_ == ShutterShape::Curve) return curve_->density(x);
  if (shape_ == ShutterShape::Gaussian) {
    const double z = (x - 0.5) * 2 * gaussian_reach;
    const double mass = normal_cdf(gaussian_reach) - normal_cdf(-gaussian_reach);
    return 2 * gaussian_reach * std::exp(-z * z / 2) / std::sqrt(2 * M_PI) / mass;
  }
  if (ramp_ == 0) return 1;
  const double a = ramp_, h = 1 / (1 - a);
  if (x < a) return h * x / a;
  if (x > 1 - a) return h * (1 - x) / a;
  return h;
}

const NamedTable<ShutterShapeEntry>& shutter_shapes() {
  static const NamedTable<ShutterShapeEntry> table(
      "--shutter-shape",
      {{"box", "a mechanical shutter: every open instant counts the same", ShutterShape::Box},
       {"tent", "rises linearly to the middle and falls again", ShutterShape::Tent},
       {"gaussian", "σ = open interval/6, truncated at ±3σ", ShutterShape::Gaussian},
       {"trapezoid", "linear ramps of --shutter-ramp each", ShutterShape::Trapezoid}});
  return table;
}

}  // namespace shutter
