#include "frame_comparison.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/image_metrics.h"
#include "io/image_file.h"

namespace shutter::testing {

// The RMSE is analysis/image_metrics.h's; the rest by hand rather than through OpenImageIO's
// compare, which would load its 130-odd libraries into every test process for a loop over
// pixels. tests/frame_comparison_test.cpp holds it to known differences.
FrameComparison compare_frames(const Image& frame, const Image& golden, double pixel_tolerance) {
  if (frame.width() != golden.width() || frame.height() != golden.height()) {
    throw std::runtime_error("frame and golden frame differ in size");
  }
  FrameComparison result;
  std::size_t failing = 0;
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      const Color a = frame.at(x, y), b = golden.at(x, y);
      const double d[3] = {std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)};
      const double worst = std::max({d[0], d[1], d[2]});
      failing += worst > pixel_tolerance;
      if (worst > result.max_error) result = {.max_error = worst, .max_x = x, .max_y = y};
    }
  }
  const double pixels = static_cast<double>(frame.width()) * frame.height();
  result.rmse = frame_error(frame, golden).rmse;
  result.failing_fraction = static_cast<double>(failing) / pixels;
  return result;
}

void write_difference(const std::string& path, const Image& frame, const Image& golden,
                      float gain) {
  Image out(frame.width(), frame.height());
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      const Color a = frame.at(x, y), b = golden.at(x, y);
      out.at(x, y) = {gain * std::abs(a.r - b.r), gain * std::abs(a.g - b.g),
                      gain * std::abs(a.b - b.b)};
    }
  }
  write_image(path, out);
}

}  // namespace shutter::testing
