#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sampling/draw_fields.h"

namespace shutter {

// A uniformly random permutation of 0..n-1 into out (n = draws.size() = out.size()), taking
// field `k` of each draw; rng supplies the rare replacement of a rejected field. Inside-out
// Fisher–Yates, so out needs no 0..n-1 written first.
inline void random_permutation(std::span<const std::uint64_t> draws, int k, SplitMix64& rng,
                               std::span<std::uint32_t> out) {
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const std::uint32_t j = field_below(field(draws[i], k), static_cast<std::uint32_t>(i + 1), rng);
    out[i] = out[j];
    out[j] = static_cast<std::uint32_t>(i);
  }
}

// n values, one uniformly placed in each of n equal slabs of [0,1), in random order: a shuffled
// 1D stratification, written to out[0], out[stride], ... It takes draws[i]'s fields 0 (the
// shuffle) and 1 (the place within the slab) and leaves field 2 to the caller.
inline void shuffled_strata(std::span<const std::uint64_t> draws, SplitMix64& rng,
                            std::vector<std::uint32_t>& scratch, double* out, std::size_t stride) {
  const std::size_t n = draws.size();
  scratch.resize(n);
  random_permutation(draws, 0, rng, scratch);
  const double inverse = 1.0 / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i * stride] = (scratch[i] + unit_of(field(draws[i], 1))) * inverse;
  }
}

}  // namespace shutter
