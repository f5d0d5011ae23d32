#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/named_table.h"

namespace shutter {

// The spatial anti-aliasing filter h of the frame equation (docs/design.md). Each pixel's pattern
// is mapped onto the filter's support square [-r, r]² around the pixel centre (per-pixel supports,
// so pixels never write to each other and tiles stay independent), and each sample is weighted by
// h: the lecture's estimate Σ f·h / Σ h. All filters here are separable, h(x, y) = g(x)·g(y).
class PixelFilter {
 public:
  explicit PixelFilter(double radius) : radius_(radius) {}
  virtual ~PixelFilter() = default;

  virtual std::string name() const = 0;
  double radius() const { return radius_; }
  // h at offset (dx, dy) from the pixel centre, in pixels; 0 beyond the radius.
  double weight(double dx, double dy) const { return profile(dx) * profile(dy); }
  // The 1D profile g, normalised so that it integrates to 1 over [-r, r].
  virtual double profile(double x) const = 0;
  // Whether h is the same everywhere on the support, so that Σ f·h / Σ h is a plain mean and
  // an integrator may skip the weights.
  virtual bool uniform() const { return false; }
  // The mass of h's negative lobes over that of its positive lobe, on the support square: 0 for
  // a filter that is nowhere negative. Integrators guard their estimate by it (positive_lobe.h).
  virtual double negative_share() const { return 0; }

 private:
  double radius_;
};

// The unit pixel square at radius 0.5: the lecture's "simple variant", a plain average.
class BoxFilter final : public PixelFilter {
 public:
  explicit BoxFilter(double radius = 0.5) : PixelFilter(radius) {}
  std::string name() const override { return "box"; }
  double profile(double x) const override;
  bool uniform() const override { return true; }
};

class TentFilter final : public PixelFilter {
 public:
  explicit TentFilter(double radius = 1.0) : PixelFilter(radius) {}
  std::string name() const override { return "tent"; }
  double profile(double x) const override;
};

// A Gaussian of standard deviation r/3, shifted down to reach 0 at the radius.
class GaussianFilter final : public PixelFilter {
 public:
  explicit GaussianFilter(double radius = 1.5);
  std::string name() const override { return "gaussian"; }
  double profile(double x) const override;

 private:
  double normalisation_;
};

// Mitchell–Netravali with B = C = 1/3, its natural support of 2 scaled to the radius. It has
// negative lobes, so a pixel's weight sum can fall below its sample count.
class MitchellFilter final : public PixelFilter {
 public:
  explicit MitchellFilter(double radius = 2.0);
  std::string name() const override { return "mitchell"; }
  double profile(double x) const override;
  double negative_share() const override { return negative_share_; }

 private:
  double negative_share_;
};

// A filter of the table: its name and help line, the radius it takes when none is given, and
// how to make it at a radius.
struct FilterEntry {
  std::string name;
  std::string help;
  double default_radius;
  std::function<std::unique_ptr<PixelFilter>(double radius)> make;
};

const NamedTable<FilterEntry>& filters();  // --filter

// Radii below this are refused: a support narrower than a thousandth of a pixel catches no
// sample, and its weights underflow.
inline constexpr double min_filter_radius = 1e-3, max_filter_radius = 8;

// The filter `name` at `radius` (its default when none is given). Throws InputError for an
// unknown name or a radius outside [min_filter_radius, max_filter_radius].
std::unique_ptr<PixelFilter> make_filter(const std::string& name,
                                         std::optional<double> radius = {});

}  // namespace shutter
