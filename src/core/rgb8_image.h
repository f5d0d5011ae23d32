#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shutter {

// An 8-bit sRGB frame, interleaved RGB: what PNGs and videos hold, and what decoding returns.
struct Rgb8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3

  Rgb8Image() = default;
  Rgb8Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3) {}

  std::uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * width * 3; }
  const std::uint8_t* row(int y) const {
    return pixels.data() + static_cast<std::size_t>(y) * width * 3;
  }
  bool operator==(const Rgb8Image&) const = default;
};

}  // namespace shutter
