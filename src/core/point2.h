#pragma once

namespace shutter {

// A position on the film, in pixels (x right, y down).
struct Point2 {
  double x = 0, y = 0;
};

}  // namespace shutter
