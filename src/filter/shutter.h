#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/named_table.h"
#include "filter/shutter_curve.h"

namespace shutter {

// The temporal filter s of the frame equation (docs/design.md): when the shutter opens and closes,
// as fractions of the frame interval after the frame's time (a 180° shutter is open = 0, close =
// 0.5; a tent over two frame intervals is open = -0.5, close = 1.5), and how its sensitivity varies
// while open. open == close is the instantaneous exposure that strobes.
//
// The shape is applied by importance mapping: a pattern's t in [0,1) goes through the shape's
// inverse CDF, so samples keep equal weight, the pattern's stratification in time carries over,
// and a frame is normalised whatever the shape: a longer shutter blurs and never brightens.
enum class ShutterShape {
  Box,        // a mechanical shutter: every open instant counts the same
  Tent,       // rises linearly to the middle and falls again
  Gaussian,   // a Gaussian of σ = (close − open)/6, truncated at ±3σ
  Trapezoid,  // linear opening and closing ramps of `ramp` of the interval each
  Curve,      // a measured curve (filter/shutter_curve.h)
};

class Shutter {
 public:
  static Shutter from_angle(double degrees) { return Shutter(0.0, degrees / 360.0); }
  Shutter(double open, double close, ShutterShape shape = ShutterShape::Box, double ramp = 0.25);
  // A measured curve; one of constant weight is the box shape, bit for bit.
  Shutter(double open, double close, ShutterCurve curve);

  double open() const { return open_; }
  double close() const { return close_; }
  bool instantaneous() const { return close_ <= open_; }
  // Whether every open instant counts the same: the box.
  bool uniform() const { return shape_ == ShutterShape::Box; }
  bool curved() const { return shape_ == ShutterShape::Curve; }

  // Where in [0, 1] of the open interval a pattern's t falls after importance mapping. Every
  // sample asks, and the box shape (the default) needs no mapping: that case is inline.
  double warp(double tau) const { return shape_ == ShutterShape::Box ? tau : shaped_warp(tau); }
  // The shape's density over [0, 1] of the open interval: integrates to 1.
  double density(double x) const;

  // Absolute time (seconds) of a pattern's t in [0,1) for the frame starting at frame_time.
  double time_at(double tau, double frame_time, double frame_duration) const {
    return frame_time + (open_ + warp(tau) * (close_ - open_)) * frame_duration;
  }

  // When the shutter opens and closes (seconds) for frame number `frame`, frames
  // frame_duration apart: the interval every integrator renders that frame over, or under a
  // rolling shutter, the first line's.
  struct Interval {
    double open, close;
  };
  Interval interval_of(std::int64_t frame, double frame_duration) const {
    const double frame_time = static_cast<double>(frame) * frame_duration;
    return {time_at(0, frame_time, frame_duration), time_at(1, frame_time, frame_duration)};
  }
  // From the first line's opening to the last line's closing, when the readout delays the
  // last line by `readout_skew` of a frame interval (Camera::readout_skew): what the frame's
  // motion must cover. The interval itself for a global shutter.
  Interval span_of(std::int64_t frame, double frame_duration, double readout_skew) const {
    const Interval first = interval_of(frame, frame_duration);
    return {first.open, first.close + readout_skew * frame_duration};
  }

 private:
  double shaped_warp(double tau) const;

  double open_;
  double close_;
  ShutterShape shape_;
  double ramp_;                        // Box is a trapezoid with ramp 0, Tent with ramp 1/2
  std::optional<ShutterCurve> curve_;  // Curve only
};

struct ShutterShapeEntry {
  std::string name;
  std::string help;
  ShutterShape shape;
};

const NamedTable<ShutterShapeEntry>& shutter_shapes();  // --shutter-shape

}  // namespace shutter
