#include "analysis/temporal_alias.h"

#include <cmath>

namespace shutter {

double apparent_wheel_speed(double speed, int spokes, double fps) {
  const double f = spokes * speed;
  return (f - fps * std::round(f / fps)) / spokes;
}

double apparent_pattern_shift(double period, double shift_per_frame) {
  const double cycles = shift_per_frame / period;
  return period * (cycles - std::round(cycles));
}

}  // namespace shutter
