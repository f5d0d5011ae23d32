#pragma once

#include <cstdint>
#include <memory>

#include "sampling/model_verdicts.h"
#include "sampling/pattern.h"

namespace shutter {

// A 3D pattern whose space-time shape follows each pixel's motion (--space-time motion).
//   - A pattern that shapes its own strata (PatternTraits::shapes_to_motion: the stratified
//     ones) shapes them to the pixel's speed and heading, a still pixel's to space alone; a
//     pixel where parts move at different speeds (a spoke passing the still rim) gets the
//     padded points, which stratify space and time each fully.
//   - Any other pattern gives a pixel its joint or its padded points, whichever the moving-bar
//     model finds the more accurate for what moves there (sampling/model_verdicts.h).
// The renderer asks only under an open shutter: an instantaneous one gets the joint points.
class MotionShapedPattern final : public Pattern {
 public:
  MotionShapedPattern(std::unique_ptr<Pattern> joint, std::unique_ptr<Pattern> padded);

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
  void generate_moving_pixels(std::span<const std::uint64_t> keys, const PixelMotion& motion,
                              std::span<SamplePoint> out,
                              std::span<std::size_t> placed) const override;

  // Which of the ways a pixel of n points moving so gets its points.
  enum class Shape { Joint, Shaped, Padded };
  Shape shape_for(std::size_t n, const PixelMotion& motion) const;

 private:
  std::unique_ptr<Pattern> joint_, padded_;
  bool shapes_;
  ModelVerdicts joint_or_padded_;
};

}  // namespace shutter
