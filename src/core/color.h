#pragma once

namespace shutter {

// Linear RGB radiance. Scenes are flat-coloured, so colour is all a sample carries.
struct Color {
  float r = 0, g = 0, b = 0;

  constexpr Color operator+(const Color& o) const { return {r + o.r, g + o.g, b + o.b}; }
  constexpr Color operator-(const Color& o) const { return {r - o.r, g - o.g, b - o.b}; }
  constexpr Color operator*(float s) const { return {r * s, g * s, b * s}; }
  constexpr Color& operator+=(const Color& o) {
    r += o.r;
    g += o.g;
    b += o.b;
    return *this;
  }
  constexpr bool operator==(const Color&) const = default;
};

}  // namespace shutter
