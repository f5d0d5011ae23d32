#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/image.h"

namespace shutter {

// Errors of a frame A against a reference B, over all pixels and the three channels, in the
// linear values the renderer computes.
// A non-finite value has no error: it makes the frame's MSE, RMSE, PSNR and relMSE NaN, so
// that no threshold on them passes, and is counted, per input, so that a report can say which
// input is broken and how badly.
struct FrameError {
  double mse = 0;
  double rmse = 0;
  double psnr = 0;    // 10 log10(1 / MSE): peak 1; infinite for identical frames
  double relmse = 0;  // mean of (a − b)² / (b² + 0.01), which weighs dark regions fairly
  std::uint64_t nonfinite_a = 0, nonfinite_b = 0;  // pixels with a NaN or infinite channel

  bool finite() const { return nonfinite_a == 0 && nonfinite_b == 0; }
};

FrameError frame_error(const Image& a, const Image& b);  // sizes must match

// Accumulates a sequence's errors frame by frame, so sequences of any length stream through.
// Flicker is the RMS over frames n ≥ 1 of (Aₙ − Aₙ₋₁) − (Bₙ − Bₙ₋₁): zero when A changes from
// frame to frame exactly as the reference does.
class SequenceError {
 public:
  FrameError add(const Image& a, const Image& b);

  std::size_t frames() const { return frames_; }
  FrameError overall() const;  // MSE and relMSE averaged over frames, non-finite pixels summed
  double flicker() const;      // 0 for a single frame

 private:
  std::size_t frames_ = 0;
  double mse_sum_ = 0, relmse_sum_ = 0;
  std::uint64_t nonfinite_a_ = 0, nonfinite_b_ = 0;
  double flicker_sum_ = 0;
  std::size_t flicker_count_ = 0;
  std::optional<Image> previous_a_, previous_b_;
};

double psnr_of(double mse);

}  // namespace shutter
