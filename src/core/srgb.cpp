#include "core/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace shutter {

namespace {

double srgb_decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

// Decision thresholds between neighbouring codes: code c is chosen for linear values in
// [threshold[c-1], threshold[c]).
const std::array<float, 255>& thresholds() {
  static const std::array<float, 255> table = [] {
    std::array<float, 255> t{};
    for (int c = 0; c < 255; ++c) t[c] = static_cast<float>(srgb_decode((c + 0.5) / 255.0));
    return t;
  }();
  return table;
}

// Encoding is a table lookup, not a search (video and PNG frames convert every pixel): [0, 1]
// is cut into bins of 1/8192, narrower than the closest two thresholds (3.0e-4 apart, on the
// linear toe), so a bin holds at most one threshold; first_code[b] counts the thresholds below
// bin b and one comparison settles the rest. Multiplying a float by 8192 is exact, so the bin
// is exactly floor(8192·x).
constexpr int bins = 8192;

const std::array<std::uint8_t, bins + 1>& first_codes() {
  static const std::array<std::uint8_t, bins + 1> table = [] {
    std::array<std::uint8_t, bins + 1> first{};
    const auto& t = thresholds();
    int code = 0;
    for (int b = 0; b <= bins; ++b) {
      while (code < 255 && t[code] <= static_cast<float>(b) / bins) ++code;
      first[b] = static_cast<std::uint8_t>(code);
    }
    return first;
  }();
  return table;
}

}  // namespace

std::uint8_t linear_to_srgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also maps NaN to black
  const auto& t = thresholds();
  const int bin = static_cast<int>(std::min(linear, 1.0f) * static_cast<float>(bins));
  const int code = first_codes()[bin];
  return static_cast<std::uint8_t>(code < 255 && linear >= t[code] ? code + 1 : code);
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
