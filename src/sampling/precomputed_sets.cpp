#include "sampling/precomputed_sets.h"

#include <algorithm>

#include "core/hash.h"
#include "sampling/randomization.h"

namespace shutter {

std::size_t place_precomputed(const PrecomputedSets<SamplePoint>::Pool& pool, std::uint64_t key,
                              int dims, bool shift, std::span<SamplePoint> out) {
  const auto& set = pool[mix64(key) % pool.size()];
  const std::size_t placed = std::min(set.size(), out.size());
  if (shift) {
    toroidal_shift(key, dims, {set.data(), placed}, out);
  } else {
    std::copy_n(set.begin(), placed, out.begin());
  }
  return placed;
}

}  // namespace shutter
