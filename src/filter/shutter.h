#pragma once

namespace shutter {

// The temporal filter s of DESIGN §1: when the shutter opens and closes, as fractions of the
// frame interval after the frame's time (a 180° shutter is open = 0, close = 0.5). open ==
// close is the instantaneous exposure that strobes. The shutter is a box: every instant it is
// open counts equally, so a longer shutter blurs and never brightens.
class Shutter {
 public:
  static Shutter from_angle(double degrees) { return Shutter(0.0, degrees / 360.0); }
  Shutter(double open, double close) : open_(open), close_(close) {}

  double open() const { return open_; }
  double close() const { return close_; }
  bool instantaneous() const { return close_ <= open_; }

  // Absolute time (seconds) of a pattern's t in [0,1) for the frame starting at frame_time.
  double time_at(double tau, double frame_time, double frame_duration) const {
    return frame_time + (open_ + tau * (close_ - open_)) * frame_duration;
  }

 private:
  double open_;
  double close_;
};

}  // namespace shutter
