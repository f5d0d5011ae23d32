#include "core/srgb.h"

#include <array>
#include <cmath>

namespace shutter {

namespace {

double srgb_decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

// Decision thresholds between neighbouring codes, so encoding is a table search rather than
// a pow() per channel: code c is chosen for linear values in [threshold[c-1], threshold[c]).
const std::array<float, 255>& thresholds() {
  static const std::array<float, 255> table = [] {
    std::array<float, 255> t{};
    for (int c = 0; c < 255; ++c) t[c] = static_cast<float>(srgb_decode((c + 0.5) / 255.0));
    return t;
  }();
  return table;
}

}  // namespace

std::uint8_t linear_to_srgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also maps NaN to black
  const auto& t = thresholds();
  int lo = 0, hi = 255;
  while (lo < hi) {
    int mid = (lo + hi) / 2;
    if (linear < t[mid]) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return static_cast<std::uint8_t>(lo);
}

float srgb8_to_linear(std::uint8_t code) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int c = 0; c < 256; ++c) t[c] = static_cast<float>(srgb_decode(c / 255.0));
    return t;
  }();
  return table[code];
}

Rgb8Image to_srgb8(const Image& image) {
  Rgb8Image out(image.width(), image.height());
  std::uint8_t* dst = out.pixels.data();
  const Color* src = image.data();
  const std::size_t count = static_cast<std::size_t>(image.width()) * image.height();
  for (std::size_t i = 0; i < count; ++i) {
    dst[3 * i + 0] = linear_to_srgb8(src[i].r);
    dst[3 * i + 1] = linear_to_srgb8(src[i].g);
    dst[3 * i + 2] = linear_to_srgb8(src[i].b);
  }
  return out;
}

Image to_linear(const Rgb8Image& image) {
  Image out(image.width, image.height);
  Color* dst = out.data();
  const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t i = 0; i < count; ++i) {
    dst[i] = {srgb8_to_linear(image.pixels[3 * i]), srgb8_to_linear(image.pixels[3 * i + 1]),
              srgb8_to_linear(image.pixels[3 * i + 2])};
  }
  return out;
}

}  // namespace shutter
