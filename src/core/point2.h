#pragma once

#include <cmath>

namespace shutter {

// A position on the film, in pixels (x right, y down).
struct Point2 {
  double x = 0, y = 0;
};

// A film vector's length. Not std::hypot, whose guard against overflow costs several times a
// square root, on a path the renderer takes for every packet: film distances are nowhere near
// overflowing.
inline double length(Point2 v) {
  return std::sqrt(v.x * v.x + v.y * v.y);
}

}  // namespace shutter
