#include "filter/pixel_filter.h"

#include <cmath>

#include "core/error.h"

namespace shutter {

double BoxFilter::profile(double x) const {
  return (x >= -radius() && x < radius()) ? 0.5 / radius() : 0.0;
}

double TentFilter::profile(double x) const {
  const double a = std::abs(x);
  return a < radius() ? (radius() - a) / (radius() * radius()) : 0.0;
}

GaussianFilter::GaussianFilter(double radius) : PixelFilter(radius) {
  // ∫_{-r}^{r} (exp(-x²/2σ²) − exp(-r²/2σ²)) dx with σ = r/3.
  const double sigma = radius / 3;
  normalisation_ = 1.0 / (sigma * std::sqrt(2 * M_PI) * std::erf(3 / std::sqrt(2.0)) -
                          2 * radius * std::exp(-4.5));
}

double GaussianFilter::profile(double x) const {
  if (std::abs(x) >= radius()) return 0.0;
  const double sigma = radius() / 3;
  return normalisation_ * (std::exp(-x * x / (2 * sigma * sigma)) - std::exp(-4.5));
}

double MitchellFilter::profile(double x) const {
  const double s = 2.0 / radius();  // maps the radius onto the kernel's support of 2
  const double a = std::abs(x) * s;
  constexpr double B = 1.0 / 3, C = 1.0 / 3;
  double k = 0;
  if (a < 1) {
    k = (12 - 9 * B - 6 * C) * a * a * a + (-18 + 12 * B + 6 * C) * a * a + (6 - 2 * B);
  } else if (a < 2) {
    k = (-B - 6 * C) * a * a * a + (6 * B + 30 * C) * a * a + (-12 * B - 48 * C) * a +
        (8 * B + 24 * C);
  }
  return k / 6 * s;  // the kernel integrates to 1 over [-2, 2]; rescaling x rescales it by s
}

const std::vector<std::string>& filter_names() {
  static const std::vector<std::string> names = {"box", "tent", "gaussian", "mitchell"};
  return names;
}

std::unique_ptr<PixelFilter> make_filter(const std::string& name, double radius) {
  if (radius > 8 || std::isnan(radius)) {
    throw InputError("--filter-radius must be in (0, 8] pixels");
  }
  const bool fallback = radius <= 0;
  if (name == "box") return std::make_unique<BoxFilter>(fallback ? 0.5 : radius);
  if (name == "tent") return std::make_unique<TentFilter>(fallback ? 1.0 : radius);
  if (name == "gaussian") return std::make_unique<GaussianFilter>(fallback ? 1.5 : radius);
  if (name == "mitchell") return std::make_unique<MitchellFilter>(fallback ? 2.0 : radius);
  throw InputError("unknown filter '" + name + "' (choose box, tent, gaussian or mitchell)");
}

}  // namespace shutter
