#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "core/hash.h"
#include "sampling/sample_point.h"

namespace shutter {

// A small pool of point sets per size n (a fixed number of sets, or one that depends on n),
// built on first use with fixed seeds and then shared by every pixel and thread, for the
// object's lifetime. Building blocks the other callers of the same pool until done (once per
// size per run). Every pixel asks, so asking again for the size asked last writes nothing
// shared: no lock, no reference count, no cache line bouncing between the cores. Point is
// SamplePoint, or whatever form a pattern randomises fastest.
template <class Point>
class PrecomputedSets {
 public:
  using Set = std::vector<Point>;
  using Pool = std::vector<Set>;
  using Builder = std::function<Set(std::size_t n, std::uint64_t seed)>;
  using PoolSize = std::function<std::size_t(std::size_t n)>;

  PrecomputedSets(PoolSize pool_size, Builder builder)
      : pool_size_(std::move(pool_size)), builder_(std::move(builder)) {}
  PrecomputedSets(std::size_t pool_size, Builder builder)
      : PrecomputedSets([pool_size](std::size_t) { return pool_size; }, std::move(builder)) {}

  const Pool& get(std::size_t n) const {
    if (const Entry* last = last_.load(std::memory_order_acquire); last && last->n == n) {
      return last->pool;
    }
    std::lock_guard lock(mutex_);
    auto [it, inserted] = pools_.try_emplace(n, Entry{n, {}});
    if (inserted) {
      // Seeds do not depend on n, so a progressive design of n points is a prefix of one of 2n.
      for (std::size_t i = 0, size = pool_size_(n); i < size; ++i) {
        it->second.pool.push_back(builder_(n, mix64(i + 1)));
      }
    }
    last_.store(&it->second, std::memory_order_release);
    return it->second.pool;
  }

 private:
  struct Entry {
    std::size_t n;
    Pool pool;
  };
  PoolSize pool_size_;
  Builder builder_;
  mutable std::mutex mutex_;
  mutable std::map<std::size_t, Entry> pools_;  // map nodes never move
  mutable std::atomic<const Entry*> last_{nullptr};
};

// Copies set number (key mod pool size) of the pool into out, toroidally shifted by a vector
// drawn from key: how precomputed sets are reused per pixel (the lecture's "random
// translation"). Returns how many points the set has (it may be shorter than out).
std::size_t place_precomputed(const PrecomputedSets<SamplePoint>::Pool& pool, std::uint64_t key,
                              int dims, bool shift, std::span<SamplePoint> out);

}  // namespace shutter
