#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "sampling/sample_point.h"

namespace shutter {

// A small pool of point sets per size n, built on first use with fixed seeds and then shared
// by every pixel and thread, for the object's lifetime. Building blocks the other callers of
// the same pool until done (once per size per run). Every pixel asks, so asking again for the
// size asked last writes nothing shared: no lock, no reference count, no cache line bouncing
// between the cores.
class PrecomputedSets {
 public:
  using Set = std::vector<SamplePoint>;
  using Pool = std::vector<Set>;
  using Builder = std::function<Set(std::size_t n, std::uint64_t seed)>;

  PrecomputedSets(std::size_t pool_size, Builder builder)
      : pool_size_(pool_size), builder_(std::move(builder)) {}

  const Pool& get(std::size_t n) const;

 private:
  struct Entry {
    std::size_t n;
    Pool pool;
  };
  std::size_t pool_size_;
  Builder builder_;
  mutable std::mutex mutex_;
  mutable std::map<std::size_t, Entry> pools_;  // map nodes never move
  mutable std::atomic<const Entry*> last_{nullptr};
};

// Copies set number (key mod pool size) of the pool into out, toroidally shifted by a vector
// drawn from key: how precomputed sets are reused per pixel (the lecture's "random
// translation"). Returns how many points the set has (it may be shorter than out).
std::size_t place_precomputed(const PrecomputedSets::Pool& pool, std::uint64_t key, int dims,
                              bool shift, std::span<SamplePoint> out);

}  // namespace shutter
