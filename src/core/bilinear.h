#pragma once

#include <algorithm>
#include <cmath>

#include "core/image.h"

namespace shutter {

// The image at film position (x, y) between pixel centres (which sit at half-integers),
// interpolated bilinearly; positions beyond the outer centres take the edge's pixels.
inline Color bilinear(const Image& image, double x, double y) {
  const double fx = std::clamp(x - 0.5, 0.0, image.width() - 1.0);
  const double fy = std::clamp(y - 0.5, 0.0, image.height() - 1.0);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, image.width() - 1), y1 = std::min(y0 + 1, image.height() - 1);
  const auto ax = static_cast<float>(fx - x0), ay = static_cast<float>(fy - y0);
  const Color top = image.at(x0, y0) * (1 - ax) + image.at(x1, y0) * ax;
  const Color bottom = image.at(x0, y1) * (1 - ax) + image.at(x1, y1) * ax;
  return top * (1 - ay) + bottom * ay;
}

}  // namespace shutter
