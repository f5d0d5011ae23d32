#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

#include "core/pcg32.h"

namespace shutter {

// A uniformly random permutation of 0..n-1 (Fisher–Yates).
inline void random_permutation(Pcg32& rng, std::vector<std::uint32_t>& out, std::size_t n) {
  out.resize(n);
  std::iota(out.begin(), out.end(), 0u);
  for (std::size_t i = n; i > 1; --i) {
    std::swap(out[i - 1], out[rng.next_below(static_cast<std::uint32_t>(i))]);
  }
}

// n values, one uniformly placed in each of n equal slabs of [0,1), in random order: a shuffled
// 1D stratification.
inline void shuffled_strata(Pcg32& rng, std::vector<std::uint32_t>& scratch, std::size_t n,
                            double* out, std::size_t stride) {
  random_permutation(rng, scratch, n);
  const double inverse = 1.0 / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) out[i * stride] = (scratch[i] + rng.next_double()) * inverse;
}

}  // namespace shutter
