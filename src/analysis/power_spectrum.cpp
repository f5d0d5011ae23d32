#include "analysis/power_spectrum.h"

#include <cmath>
#include <complex>
#include <numbers>

#include "core/hash.h"

namespace shutter {

PowerSpectrum power_spectrum(const Pattern& pattern, std::size_t n, int radius, int sets,
                             std::uint64_t seed) {
  PowerSpectrum s;
  s.radius = radius;
  const int side = 2 * radius + 1;
  s.values.assign(static_cast<std::size_t>(side) * side, 0.0);
  std::vector<SamplePoint> points(n);
  std::vector<std::complex<double>> ex(side), ey(side);
  for (int set = 0; set < sets; ++set) {
    const std::size_t placed = pattern.generate(pixel_key(seed, 0, set, 0), points);
    std::vector<std::complex<double>> sum(s.values.size());
    for (std::size_t k = 0; k < placed; ++k) {
      // exp(−2πi f x) for every f, by powers of one root, so each point costs (2r+1)² products.
      const auto step_x = std::polar(1.0, -2 * std::numbers::pi * points[k].x);
      const auto step_y = std::polar(1.0, -2 * std::numbers::pi * points[k].y);
      ex[radius] = ey[radius] = 1.0;
      for (int f = 1; f <= radius; ++f) {
        ex[radius + f] = ex[radius + f - 1] * step_x;
        ey[radius + f] = ey[radius + f - 1] * step_y;
        ex[radius - f] = std::conj(ex[radius + f]);
        ey[radius - f] = std::conj(ey[radius + f]);
      }
      for (int fy = 0; fy < side; ++fy) {
        for (int fx = 0; fx < side; ++fx) sum[fy * side + fx] += ex[fx] * ey[fy];
      }
    }
    for (std::size_t i = 0; i < sum.size(); ++i) {
      s.values[i] += std::norm(sum[i]) / static_cast<double>(placed ? placed : 1);
    }
  }
  for (double& v : s.values) v /= sets;
  return s;
}

}  // namespace shutter
