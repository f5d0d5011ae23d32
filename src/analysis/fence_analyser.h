#pragma once

#include <optional>

#include "core/image.h"

namespace shutter {

// A window of a frame (pixels, x0 ≤ x < x1, y0 ≤ y < y1) where a pattern of period `period`
// pixels runs along x: a fence seen side-on, or a stretch of one in perspective.
struct FenceWindow {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double period = 10;
};

struct FenceMotion {
  double mean = 0;                    // mean luminance of the window
  std::optional<double> apparent_shift;  // pixels per frame along x, in (−P/2, P/2]
  std::optional<double> mean_change;     // change of the mean since the previous frame
};

// Frame after frame: the window's column-mean profile, its Fourier component at the pattern's
// frequency 1/P (whose phase step is the apparent shift), and its mean, whose frame-to-frame
// change is flicker where the picture should be steady.
class FenceTracker {
 public:
  explicit FenceTracker(const FenceWindow& window) : window_(window) {}
  FenceMotion add(const Image& frame);
  // RMS of the mean's frame-to-frame changes so far: the window's flicker.
  double flicker() const;

 private:
  FenceWindow window_;
  std::optional<double> previous_phase_, previous_mean_;
  double squared_changes_ = 0;
  int changes_ = 0;
};

}  // namespace shutter
