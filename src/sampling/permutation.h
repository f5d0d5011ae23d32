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

// A uniformly random permutation of 0..n-1 from rng's next draws, for the precomputed pools,
// where a permutation's allocations do not matter.
inline std::vector<std::uint32_t> random_permutation(std::size_t n, SplitMix64& rng) {
  std::vector<std::uint64_t> draws(n);
  rng.fill(draws);
  std::vector<std::uint32_t> permutation(n);
  random_permutation(draws, 0, rng, permutation);
  return permutation;
}

}  // namespace shutter
