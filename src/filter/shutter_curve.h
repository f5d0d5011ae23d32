#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace shutter {

// One point of a measured shutter opening curve: at `tau` of the open interval (0 opening, 1
// closing) the shutter passes `weight` of its light, on any scale.
struct CurvePoint {
  double tau, weight;
};

// The most points a curve may have: far more than any measurement, far fewer than memory holds.
inline constexpr std::size_t max_curve_points = 4096;

// [tau, weight] pairs, as a scene file or a CSV file gives them, as points.
std::vector<CurvePoint> curve_points(const std::vector<std::array<double, 2>>& pairs);

// A shutter's sensitivity through its open interval, piecewise linear between measured points
// (a leaf shutter's opening and closing ramps, a rotary disc's partial occlusion), normalised
// to integrate to 1. Applied as the built-in shapes are: a pattern's t goes through the inverse
// of its CDF, and the exact integrator weighs by its density.
class ShutterCurve {
 public:
  // What is wrong with a list of points, and which point is at fault; nullopt for a curve:
  // at least two points, tau rising strictly from 0 to 1, weights finite and not negative,
  // not all zero.
  struct Problem {
    std::size_t point;
    std::string message;
  };
  static std::optional<Problem> problem(std::span<const CurvePoint> points);

  // The points must be a curve (problem() is nullopt).
  explicit ShutterCurve(std::vector<CurvePoint> points);

  // Whether every point has the same weight: the box shape.
  bool constant() const;
  // Where in [0, 1] of the open interval a uniform u in [0, 1) lands: the CDF's inverse.
  double warp(double u) const;
  // The normalised density at x in [0, 1]; 0 outside.
  double density(double x) const;

 private:
  std::vector<CurvePoint> points_;
  std::vector<double> cdf_;  // the normalised integral up to each point
  double total_ = 0;         // the weights' integral before normalising
};

}  // namespace shutter
