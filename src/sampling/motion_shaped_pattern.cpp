#include "sampling/motion_shaped_pattern.h"

#include <algorithm>

namespace shutter {

MotionShapedPattern::MotionShapedPattern(std::unique_ptr<Pattern> joint,
                                         std::unique_ptr<Pattern> padded)
    : joint_(std::move(joint)),
      padded_(std::move(padded)),
      shapes_(joint_->traits().shapes_to_motion),
      joint_or_padded_({joint_.get(), padded_.get()}) {}

PatternTraits MotionShapedPattern::traits() const {
  // generate() gives the joint points, so their prefixes are the joint pattern's; a moving
  // pixel may get either construction's, so it may fail or refuse where either does.
  PatternTraits t = joint_->traits();
  const PatternTraits p = padded_->traits();
  t.can_fail = t.can_fail || p.can_fail;
  t.follows_motion = true;
  t.max_points = std::min(t.max_points, p.max_points);
  return t;
}

MotionShapedPattern::Shape MotionShapedPattern::shape_for(std::size_t n,
                                                          const PixelMotion& motion) const {
  if (shapes_) return motion.mixed() ? Shape::Padded : Shape::Shaped;
  return joint_or_padded_.best(n, motion) == 0 ? Shape::Joint : Shape::Padded;
}

void MotionShapedPattern::generate_moving_pixels(std::span<const std::uint64_t> keys,
                                                 const PixelMotion& motion,
                                                 std::span<SamplePoint> out,
                                                 std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  switch (shape_for(out.size() / keys.size(), motion)) {
    case Shape::Joint:
      return joint_->generate_pixels(keys, out, placed);
    case Shape::Shaped:
      return joint_->generate_shaped_pixels(keys, motion, out, placed);
    case Shape::Padded:
      return padded_->generate_pixels(keys, out, placed);
  }
}

}  // namespace shutter
