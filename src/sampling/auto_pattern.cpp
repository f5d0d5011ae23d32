#include "sampling/auto_pattern.h"

#include <algorithm>

namespace shutter {

AutoPattern::AutoPattern(std::unique_ptr<Pattern> usual, std::unique_ptr<Pattern> lattice)
    : usual_(std::move(usual)), lattice_(std::move(lattice)) {}

PatternTraits AutoPattern::traits() const {
  // generate() gives Sobol's points, so their prefixes are Sobol's; a moving pixel may get
  // either pattern's, so it may fail or refuse where either does.
  PatternTraits t = usual_->traits();
  const PatternTraits l = lattice_->traits();
  t.can_fail = t.can_fail || l.can_fail;
  t.max_points = std::min(t.max_points, l.max_points);
  return t;
}

const Pattern& AutoPattern::chosen(std::size_t n, const PixelMotion& motion) const {
  if (motion.still()) return *usual_;
  return usual_or_lattice_.first_wins(*usual_, *lattice_, n, motion) ? *usual_ : *lattice_;
}

void AutoPattern::generate_moving_pixels(std::span<const std::uint64_t> keys,
                                         std::span<const PixelMotion> motions,
                                         std::span<SamplePoint> out,
                                         std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  const std::size_t n = out.size() / keys.size();
  if (move_alike(motions)) {
    return chosen(n, motions[0]).generate_moving_pixels(keys, motions, out, placed);
  }
  for (std::size_t p = 0; p < keys.size(); ++p) {
    chosen(n, motions[p])
        .generate_moving_pixels(keys.subspan(p, 1), motions.subspan(p, 1), out.subspan(p * n, n),
                                placed.subspan(p, 1));
  }
}

}  // namespace shutter
