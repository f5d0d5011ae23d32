#pragma once

namespace shutter {

// A point of a pattern in the unit cube [0,1)^3: (x, y) map onto the pixel's filter support,
// t onto the shutter interval. Two-dimensional patterns leave t at 0.
struct SamplePoint {
  double x = 0, y = 0, t = 0;
  constexpr bool operator==(const SamplePoint&) const = default;
};

}  // namespace shutter
