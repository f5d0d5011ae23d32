#pragma once

#include <algorithm>
#include <cmath>

#include "core/image.h"

namespace shutter {

// The four pixels around film position (x, y), whose centres sit at half-integers, and the
// weights of the right and lower ones; positions beyond the outer centres take the edge's
// pixels.
struct BilinearTaps {
  int x0, y0, x1, y1;
  double ax, ay;
};
inline BilinearTaps bilinear_taps(int width, int height, double x, double y) {
  const double fx = std::clamp(x - 0.5, 0.0, width - 1.0);
  const double fy = std::clamp(y - 0.5, 0.0, height - 1.0);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  return {x0, y0, std::min(x0 + 1, width - 1), std::min(y0 + 1, height - 1), fx - x0, fy - y0};
}

// The image at film position (x, y), interpolated bilinearly between pixel centres.
inline Color bilinear(const Image& image, double x, double y) {
  const BilinearTaps t = bilinear_taps(image.width(), image.height(), x, y);
  const auto ax = static_cast<float>(t.ax), ay = static_cast<float>(t.ay);
  const Color top = image.at(t.x0, t.y0) * (1 - ax) + image.at(t.x1, t.y0) * ax;
  const Color bottom = image.at(t.x0, t.y1) * (1 - ax) + image.at(t.x1, t.y1) * ax;
  return top * (1 - ay) + bottom * ay;
}

}  // namespace shutter
