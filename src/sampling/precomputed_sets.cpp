#include "sampling/precomputed_sets.h"

#include <algorithm>

#include "core/hash.h"
#include "sampling/randomization.h"

namespace shutter {

const PrecomputedSets::Pool& PrecomputedSets::get(std::size_t n) const {
  if (const Entry* last = last_.load(std::memory_order_acquire); last && last->n == n) {
    return last->pool;
  }
  std::lock_guard lock(mutex_);
  auto [it, inserted] = pools_.try_emplace(n, Entry{n, {}});
  if (inserted) {
    // Seeds do not depend on n, so a progressive design of n points is a prefix of one of 2n.
    for (std::size_t i = 0; i < pool_size_; ++i) it->second.pool.push_back(builder_(n, mix64(i + 1)));
  }
  last_.store(&it->second, std::memory_order_release);
  return it->second.pool;
}

std::size_t place_precomputed(const PrecomputedSets::Pool& pool, std::uint64_t key, int dims,
                              bool shift, std::span<SamplePoint> out) {
  const auto& set = pool[mix64(key) % pool.size()];
  const std::size_t placed = std::min(set.size(), out.size());
  std::copy_n(set.begin(), placed, out.begin());
  if (shift) toroidal_shift(key, dims, out.first(placed));
  return placed;
}

}  // namespace shutter
