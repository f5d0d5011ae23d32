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

MitchellFilter::MitchellFilter(double radius) : PixelFilter(radius) {
  // h = g(x)·g(y): its negative lobes are where one factor is negative, its positive lobe where
  // both have one sign. With P and N the 1D masses of g above and below zero, that is 2PN
  // against P² + N². The midpoint rule on 4096 panels is far finer than the share needs.
  constexpr int panels = 4096;
  double positive = 0, negative = 0;
  for (int i = 0; i < panels; ++i) {
    const double g = profile(-radius + (i + 0.5) * 2 * radius / panels) * 2 * radius / panels;
    (g > 0 ? positive : negative) += std::abs(g);
  }
  negative_share_ = 2 * positive * negative / (positive * positive + negative * negative);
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

namespace {

template <class Filter>
std::unique_ptr<PixelFilter> make_at(double radius) {
  return std::make_unique<Filter>(radius);
}

}  // namespace

const NamedTable<FilterEntry>& filters() {
  static const NamedTable<FilterEntry> table(
      "--filter",
      {{"box", "the pixel's square at radius 0.5: a plain mean", 0.5, make_at<BoxFilter>},
       {"tent", "linear falloff to the radius", 1.0, make_at<TentFilter>},
       {"gaussian", "σ = radius/3, shifted to reach 0 at the radius", 1.5, make_at<GaussianFilter>},
       {"mitchell", "Mitchell–Netravali B = C = 1/3, with negative lobes", 2.0,
        make_at<MitchellFilter>}});
  return table;
}

std::unique_ptr<PixelFilter> make_filter(const std::string& name, std::optional<double> radius) {
  const FilterEntry& entry = filters().at(name);
  const double r = radius.value_or(entry.default_radius);
  if (!(r >= min_filter_radius && r <= max_filter_radius)) {
    throw InputError("--filter-radius " + std::to_string(r) + ": must be from " +
                     std::to_string(min_filter_radius) + " to " +
                     std::to_string(max_filter_radius) + " pixels");
  }
  return entry.make(r);
}

}  // namespace shutter
