#pragma once

#include <cstdint>
#include <memory>
#include <shared_mutex>
#include <unordered_map>

#include "sampling/moving_bar.h"
#include "sampling/pattern.h"

namespace shutter {

// A 3D pattern whose space-time shape follows each pixel's motion (--space-time motion).
//   - A pattern that shapes its own strata (PatternTraits::shapes_to_motion: the stratified
//     ones) shapes them to the pixel's speed and heading, a still pixel's to space alone; a
//     pixel where parts move at different speeds (a spoke passing the still rim) gets the
//     padded points, which stratify space and time each fully.
//   - Any other pattern gives a pixel its joint or its padded points, whichever the moving-bar
//     model (sampling/moving_bar.h) finds the more accurate for n points moving as the pixel's
//     fastest part does: its speed, heading, bars' width and their spacing, each rounded to
//     one of a few model values (a model cell). Measured on fixed trials when a render first
//     asks for a cell, then kept: so the choice is the same whatever asked before.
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
  std::size_t generate_moving(std::uint64_t key, const PixelMotion& motion,
                              std::span<SamplePoint> out) const override;
  void generate_moving_pixels(std::span<const std::uint64_t> keys,
                              std::span<const PixelMotion> motions, std::span<SamplePoint> out,
                              std::span<std::size_t> placed) const override;

  // Which of the ways a pixel of n points moving so gets its points.
  enum class Shape { Joint, Shaped, Padded };
  Shape shape_for(std::size_t n, const PixelMotion& motion) const;

  // The model bar for n points moving as `motion` says: the cell whose decision it takes.
  static MovingBar model_bar(const PixelMotion& motion);

 private:
  bool joint_wins(std::size_t n, const PixelMotion& motion) const;

  std::unique_ptr<Pattern> joint_, padded_;
  bool shapes_;
  // Per model cell: whether the joint points are the more accurate.
  mutable std::shared_mutex cells_mutex_;
  mutable std::unordered_map<std::uint64_t, bool> joint_wins_;
};

}  // namespace shutter
