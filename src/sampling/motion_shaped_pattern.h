#pragma once

#include <limits>
#include <memory>

#include "sampling/pattern.h"

namespace shutter {

// Speeds from `from` (inclusive) to `to` (exclusive), in sample-domain widths per shutter.
struct SpeedBand {
  double from = 0, to = std::numeric_limits<double>::infinity();
  bool holds(double speed) const { return speed >= from && speed < to; }
};

// A 3D pattern whose space-time shape follows each pixel's motion (--space-time motion). A
// pixel where parts move at different speeds (a spoke passing the still rim) gets the padded
// pattern's points, which stratify space and time each fully. Otherwise a pattern that shapes
// its strata (PatternTraits::shapes_to_motion) shapes them to the pixel's speed, a still
// pixel's to space alone; any other pattern gives pixels whose speed is in `joint_speeds` the
// joint points and the rest the padded ones (where the moving-bar model finds each ahead for
// that pattern: docs/sampling.md).
// The renderer asks only under an open shutter: an instantaneous one gets the joint points.
class MotionShapedPattern final : public Pattern {
 public:
  MotionShapedPattern(std::unique_ptr<Pattern> joint, std::unique_ptr<Pattern> padded,
                      SpeedBand joint_speeds);

  // The pattern's own name: shaping to motion is what a pattern means by default.
  std::string name() const override { return joint_->name(); }
  int dimensions() const override { return 3; }
  PatternTraits traits() const override;
  // Without a motion, a still pixel's points.
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override {
    return joint_->generate(key, out);
  }
  void generate_pixels(std::span<const std::uint64_t> keys, std::span<SamplePoint> out,
                       std::span<std::size_t> placed) const override {
    joint_->generate_pixels(keys, out, placed);
  }
  std::size_t generate_moving(std::uint64_t key, const PixelMotion& motion,
                              std::span<SamplePoint> out) const override;
  void generate_moving_pixels(std::span<const std::uint64_t> keys,
                              std::span<const PixelMotion> motions, std::span<SamplePoint> out,
                              std::span<std::size_t> placed) const override;

  // Which of the ways a pixel moving so gets its points.
  enum class Shape { Joint, Shaped, Padded };
  Shape shape_for(const PixelMotion& motion) const;

 private:
  std::unique_ptr<Pattern> joint_, padded_;
  SpeedBand joint_speeds_;
};

}  // namespace shutter
