#pragma once

#include <cstddef>
#include <vector>

#include "core/color.h"
#include "core/dcheck.h"

namespace shutter {

// A frame in linear light: what the renderer produces and the EXR writer stores.
class Image {
 public:
  Image() = default;
  Image(int width, int height) : width_(width), height_(height), pixels_(size(width, height)) {}

  int width() const { return width_; }
  int height() const { return height_; }
  Color& at(int x, int y) { return pixels_[index(x, y)]; }
  const Color& at(int x, int y) const { return pixels_[index(x, y)]; }
  const Color* data() const { return pixels_.data(); }
  Color* data() { return pixels_.data(); }
  bool operator==(const Image&) const = default;

 private:
  static std::size_t size(int w, int h) { return static_cast<std::size_t>(w) * h; }
  std::size_t index(int x, int y) const {
    SHUTTER_DCHECK(x >= 0 && x < width_ && y >= 0 && y < height_);
    return static_cast<std::size_t>(y) * width_ + x;
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<Color> pixels_;
};

}  // namespace shutter
