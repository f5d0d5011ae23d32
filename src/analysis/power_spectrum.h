#pragma once

#include <cstdint>
#include <vector>

#include "sampling/pattern.h"

namespace shutter {

// The periodogram P(f) = |Σ_k exp(−2πi f·p_k)|² / n of a pattern's (x, y) points at integer
// frequencies f in [−r, r]², averaged over `sets` independent pixels: the lecture's picture of
// a pattern's spectrum. Blue-noise patterns are dark near the origin; regular ones show spikes.
struct PowerSpectrum {
  int radius = 0;
  std::vector<double> values;  // (2r+1)², row-major from (−r, −r)
  double at(int fx, int fy) const {
    return values[static_cast<std::size_t>(fy + radius) * (2 * radius + 1) + (fx + radius)];
  }
};

PowerSpectrum power_spectrum(const Pattern& pattern, std::size_t n, int radius, int sets,
                             std::uint64_t seed);

}  // namespace shutter
