#include "core/srgb.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace shutter {

namespace {

double srgb_decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

// Encoding is a table lookup, not a search (video and PNG frames convert every pixel): [0, 1]
// is cut into bins of 1/8192, narrower than the closest two decision thresholds between
// neighbouring codes (3.0e-4 apart, on the linear toe), so a bin holds at most one threshold;
// first_code[b] counts the thresholds below bin b and one comparison settles the rest.
// Multiplying a float by 8192 is exact, so the bin is exactly floor(8192·x).
class SrgbEncoder {
 public:
  static constexpr int bins = 8192;

  SrgbEncoder() {
    // Code c is chosen for linear values in [threshold[c-1], threshold[c]).
    for (int c = 0; c < 255; ++c) {
      threshold_[c] = static_cast<float>(srgb_decode((c + 0.5) / 255.0));
    }
    int code = 0;
    for (int b = 0; b <= bins; ++b) {
      while (code < 255 && threshold_[code] <= static_cast<float>(b) / bins) ++code;
      first_code_[b] = static_cast<std::uint8_t>(code);
    }
  }

  std::uint8_t encode(float linear) const {
    if (!(linear > 0.0f)) return 0;  // also maps NaN to black
    const int code = first_code_[static_cast<int>(std::min(linear, 1.0f) * bins)];
    return static_cast<std::uint8_t>(code < 255 && linear >= threshold_[code] ? code + 1 : code);
  }

 private:
  std::array<float, 255> threshold_;
  std::array<std::uint8_t, bins + 1> first_code_;
};

const SrgbEncoder& encoder() {
  static const SrgbEncoder instance;
  return instance;
}

}  // namespace

std::uint8_t linear_to_srgb8(float linear) { return encoder().encode(linear); }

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
  const SrgbEncoder& e = encoder();
  for (std::size_t i = 0; i < count; ++i) {
    dst[3 * i + 0] = e.encode(src[i].r);
    dst[3 * i + 1] = e.encode(src[i].g);
    dst[3 * i + 2] = e.encode(src[i].b);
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
