#include "analysis/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

namespace shutter {

namespace {

void check_sizes(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) {
    throw std::invalid_argument("frames differ in size: " + std::to_string(a.width()) + "x" +
                                std::to_string(a.height()) + " and " +
                                std::to_string(b.width()) + "x" + std::to_string(b.height()));
  }
}

std::size_t channel_count(const Image& image) {
  return static_cast<std::size_t>(image.width()) * image.height() * 3;
}

const float* channels(const Image& image) { return &image.data()->r; }

std::uint64_t nonfinite_pixels(const Image& image) {
  const std::span<const Color> pixels(image.data(), channel_count(image) / 3);
  return static_cast<std::uint64_t>(std::ranges::count_if(pixels, [](const Color& c) {
    return !(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
  }));
}

}  // namespace

double psnr_of(double mse) {
  if (std::isnan(mse)) return mse;
  return mse > 0 ? 10 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
}

FrameError frame_error(const Image& a, const Image& b) {
  check_sizes(a, b);
  const float* pa = channels(a);
  const float* pb = channels(b);
  const std::size_t n = channel_count(a);
  double squared = 0, relative = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = static_cast<double>(pa[i]) - pb[i];
    squared += d * d;
    relative += d * d / (static_cast<double>(pb[i]) * pb[i] + 0.01);
  }
  FrameError e;
  e.mse = n ? squared / n : 0;
  e.rmse = std::sqrt(e.mse);
  e.psnr = psnr_of(e.mse);
  e.relmse = n ? relative / n : 0;
  e.nonfinite_a = nonfinite_pixels(a);
  e.nonfinite_b = nonfinite_pixels(b);
  return e;
}

FrameError SequenceError::add(const Image& a, const Image& b) {
  const FrameError e = frame_error(a, b);
  ++frames_;
  mse_sum_ += e.mse;
  relmse_sum_ += e.relmse;
  nonfinite_a_ += e.nonfinite_a;
  nonfinite_b_ += e.nonfinite_b;
  if (previous_a_) {
    const float* pa = channels(a);
    const float* pb = channels(b);
    const float* qa = channels(*previous_a_);
    const float* qb = channels(*previous_b_);
    const std::size_t n = channel_count(a);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = (static_cast<double>(pa[i]) - qa[i]) - (static_cast<double>(pb[i]) - qb[i]);
      sum += d * d;
    }
    flicker_sum_ += n ? sum / n : 0;
    ++flicker_count_;
  }
  previous_a_ = a;
  previous_b_ = b;
  return e;
}

FrameError SequenceError::overall() const {
  FrameError e;
  if (frames_ == 0) return e;
  e.mse = mse_sum_ / frames_;
  e.rmse = std::sqrt(e.mse);
  e.psnr = psnr_of(e.mse);
  e.relmse = relmse_sum_ / frames_;
  e.nonfinite_a = nonfinite_a_;
  e.nonfinite_b = nonfinite_b_;
  return e;
}

double SequenceError::flicker() const {
  return flicker_count_ ? std::sqrt(flicker_sum_ / flicker_count_) : 0.0;
}

}  // namespace shutter
