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

void AutoPattern::generate_moving_pixels(std::span<const std::uint64_t> keys,
                                         std::span<const PixelMotion> motions,
                                         std::span<SamplePoint> out,
                                         std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  const std::size_t n = out.size() / keys.size();
  if (move_alike(motions)) return chosen(n, motions[0]).generate_pixels(keys, out, placed);
  for (std::size_t p = 0; p < keys.size(); ++p) {
    placed[p] = chosen(n, motions[p]).generate(keys[p], out.subspan(p * n, n));
  }
}

}  // namespace shutter
