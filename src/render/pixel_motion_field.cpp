#include "render/pixel_motion_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace shutter {

PixelMotionField::PixelMotionField(const Scene& scene, const Camera& film,
                                   const Shutter::Interval& interval, double filter_radius)
    : scene_(scene), film_(film), interval_(interval), filter_radius_(filter_radius) {}

PixelMotion PixelMotionField::at(int px, int py, int side) const {
  const double half = 0.5 * side;
  double slowest = std::numeric_limits<double>::infinity();
  FilmMotion fastest_part;  // the one moving fastest; still, 0, if none moves
  for (const auto& object : scene_.objects) {
    // Anything within the block's filter squares: out to their corners.
    const auto motion = object->film_motion(film_, {px + half, py + half},
                                            (half - 0.5 + filter_radius_) * std::numbers::sqrt2,
                                            interval_.open, interval_.close, scene_.duration());
    if (!motion) continue;
    slowest = std::min(slowest, motion->slowest);
    if (motion->fastest > fastest_part.fastest) fastest_part = *motion;
  }
  if (fastest_part.fastest == 0) return {};
  // In widths of the sample domain, the filter's support.
  const double support = 2 * filter_radius_;
  PixelMotion motion{.slowest = slowest / support, .fastest = fastest_part.fastest / support};
  if (fastest_part.edges_across) {
    const Point2 shift = fastest_part.shift;
    const double distance = length(shift);
    motion.heading_x = std::abs(shift.x) / distance;
    motion.heading_y = std::abs(shift.y) / distance;
    motion.heading_known = true;
  }
  // The bars where the object knows them and the film scale there is finite.
  if (fastest_part.bar_width > 0 && std::isfinite(fastest_part.bar_width) &&
      std::isfinite(fastest_part.bar_period)) {
    motion.bar_width = fastest_part.bar_width / support;
    motion.bar_period = fastest_part.bar_period / support;
  }
  return motion;
}

}  // namespace shutter
