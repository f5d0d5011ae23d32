#pragma once

#include <string>

#include "core/image.h"

namespace shutter::testing {

// A frame against its golden frame: RMSE over all channels, and the pixels beyond a tolerance.
struct FrameComparison {
  double rmse = 0;
  double failing_fraction = 0;  // pixels with a channel off by more than the pixel tolerance
  double max_error = 0;
  int max_x = 0, max_y = 0;     // where max_error is
};

FrameComparison compare_frames(const Image& frame, const Image& golden, double pixel_tolerance);

// Writes |frame − golden| scaled by `gain` as an EXR, for a person to look at.
void write_difference(const std::string& path, const Image& frame, const Image& golden,
                      float gain = 10.0f);

}  // namespace shutter::testing
