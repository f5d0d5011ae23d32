#pragma once

#include <cmath>

#include "core/color.h"
#include "core/luminance.h"

namespace shutter {

// The corner refiner's reconstruction of one square from its corners A (top left), B (top
// right), C (bottom left), D (bottom right) and centre E. Both rules are exact for images
// that are linear in x and y.

namespace detail {
inline Color weighted(double wa, const Color& a, double wb, const Color& b, double wc,
                      const Color& c, double wd, const Color& d, double we, const Color& e) {
  auto mix = [&](float Color::*channel) {
    return static_cast<float>(wa * a.*channel + wb * b.*channel + wc * c.*channel +
                              wd * d.*channel + we * e.*channel);
  };
  return {mix(&Color::r), mix(&Color::g), mix(&Color::b)};
}
}  // namespace detail

// The lecture's leaf rule, ½E + ⅛(A + B + C + D).
inline Color square_value(const Color& a, const Color& b, const Color& c, const Color& d,
                          const Color& e) {
  return detail::weighted(0.125, a, 0.125, b, 0.125, c, 0.125, d, 0.5, e);
}

// Where refinement stops in a square whose samples still disagree: the square is cut along
// the diagonal whose end samples agree best (the edge most likely runs along it) into two
// triangles, each worth the mean of its three corners and E on its long side. For diagonal
// P–Q and off-diagonal corners R, S: (2P + 2Q + 2E + R + S) / 8.
inline Color split_square_value(const Color& a, const Color& b, const Color& c, const Color& d,
                                const Color& e) {
  if (std::abs(luminance(a) - luminance(d)) <= std::abs(luminance(b) - luminance(c))) {
    return detail::weighted(0.25, a, 0.125, b, 0.125, c, 0.25, d, 0.25, e);
  }
  return detail::weighted(0.125, a, 0.25, b, 0.25, c, 0.125, d, 0.25, e);
}

}  // namespace shutter
