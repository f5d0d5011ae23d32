#include <cmath>
#include <numbers>

#include "scene/scene.h"

namespace shutter {

double WheelDesc::spoke_outer_x() const {
  const double r = rim_inner_radius();
  const double half = 0.5 * spoke_width;
  return std::sqrt(r * r - half * half);
}

double WheelDesc::angle_at(double t) const {
  const double acceleration = (speed_end - speed_start) / duration;
  const double revolutions = speed_start * t + 0.5 * acceleration * t * t;
  return phase_degrees * std::numbers::pi / 180.0 + 2.0 * std::numbers::pi * revolutions;
}

double WheelDesc::speed_at(double t) const {
  return speed_start + (speed_end - speed_start) * t / duration;
}

double WheelDesc::angular_speed_at(double t) const {
  return 2.0 * std::numbers::pi * speed_at(t);
}

}  // namespace shutter
