#include "sampling/motion_shaped_pattern.h"

#include <algorithm>

namespace shutter {

MotionShapedPattern::MotionShapedPattern(std::unique_ptr<Pattern> joint,
                                         std::unique_ptr<Pattern> padded, SpeedBand joint_speeds)
    : joint_(std::move(joint)), padded_(std::move(padded)), joint_speeds_(joint_speeds) {}

PatternTraits MotionShapedPattern::traits() const {
  // generate() gives the joint points, so their prefixes are the joint pattern's; a moving
  // pixel may get either construction's, so it may fail or refuse where either does.
  PatternTraits t = joint_->traits();
  const PatternTraits p = padded_->traits();
  t.can_fail = t.can_fail || p.can_fail;
  t.shapes_to_motion = true;
  t.max_points = std::min(t.max_points, p.max_points);
  return t;
}

MotionShapedPattern::Shape MotionShapedPattern::shape_for(const PixelMotion& motion) const {
  // A pattern that shapes its strata gives a still pixel spatial strata alone: its value does
  // not depend on when in the shutter a sample falls.
  if (joint_->traits().shapes_to_motion) return motion.mixed() ? Shape::Padded : Shape::Shaped;
  if (motion.mixed()) return Shape::Padded;
  return joint_speeds_.holds(motion.fastest) ? Shape::Joint : Shape::Padded;
}

std::size_t MotionShapedPattern::generate_moving(std::uint64_t key, const PixelMotion& motion,
                                                 std::span<SamplePoint> out) const {
  switch (shape_for(motion)) {
    case Shape::Joint:
      return joint_->generate(key, out);
    case Shape::Shaped:
      return joint_->generate_moving(key, motion, out);
    case Shape::Padded:
      return padded_->generate(key, out);
  }
  return 0;
}

void MotionShapedPattern::generate_moving_pixels(std::span<const std::uint64_t> keys,
                                                 std::span<const PixelMotion> motions,
                                                 std::span<SamplePoint> out,
                                                 std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  // A packet of still pixels (most of a frame, often) keeps the joint pattern's batch path.
  if (shape_for({}) == Shape::Joint && std::ranges::all_of(motions, &PixelMotion::still)) {
    joint_->generate_pixels(keys, out, placed);
    return;
  }
  const std::size_t n = out.size() / keys.size();
  for (std::size_t p = 0; p < keys.size(); ++p) {
    placed[p] = generate_moving(keys[p], motions[p], out.subspan(p * n, n));
  }
}

}  // namespace shutter
