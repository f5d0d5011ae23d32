#include "sampling/auto_pattern.h"

#include <algorithm>

namespace shutter {

namespace {

std::vector<const Pattern*> pointers(const std::vector<std::unique_ptr<Pattern>>& patterns) {
  std::vector<const Pattern*> raw;
  for (const auto& p : patterns) raw.push_back(p.get());
  return raw;
}

}  // namespace

AutoPattern::AutoPattern(std::vector<std::unique_ptr<Pattern>> candidates)
    : candidates_(std::move(candidates)), verdicts_(pointers(candidates_)) {}

PatternTraits AutoPattern::traits() const {
  // generate() gives the usual points, so their prefixes are its; a moving pixel may get any
  // candidate's, so it may fail or refuse where any does.
  PatternTraits t = usual().traits();
  for (const auto& c : candidates_) {
    t.can_fail = t.can_fail || c->traits().can_fail;
    t.max_points = std::min(t.max_points, c->traits().max_points);
  }
  t.follows_motion = true;
  return t;
}

const Pattern& AutoPattern::chosen(std::size_t n, const PixelMotion& motion) const {
  if (motion.still()) return usual();
  return *candidates_[verdicts_.best(n, motion)];
}

}  // namespace shutter
