#pragma once

#include <cstdint>
#include <vector>

#include "core/dcheck.h"
#include "render/sample_value.h"

namespace shutter {

// The corner refiner's samples within one tile, keyed by lattice position (x, y in lattice
// units relative to the tile's corner, 0..side inclusive), so that a corner shared by
// neighbouring squares, pixels and levels is traced once. Dense, and reset in O(1) by a
// generation count, because one is reused for every tile a thread renders.
class LatticeCache {
 public:
  void reset(int side) {
    const auto needed = static_cast<std::size_t>(side + 1) * (side + 1);
    if (values_.size() < needed) {
      values_.resize(needed);
      stamps_.assign(needed, 0);
      generation_ = 0;
    }
    stride_ = side + 1;
    ++generation_;
  }
  // Marks (x, y) as taken and returns true if it was not yet.
  bool claim(int x, int y) {
    std::uint32_t& stamp = stamps_[index(x, y)];
    if (stamp == generation_) return false;
    stamp = generation_;
    return true;
  }
  SampleValue& at(int x, int y) { return values_[index(x, y)]; }
  const SampleValue& at(int x, int y) const { return values_[index(x, y)]; }

 private:
  std::size_t index(int x, int y) const {
    SHUTTER_DCHECK(x >= 0 && x < stride_ && y >= 0 && y < stride_);
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(stride_) +
           static_cast<std::size_t>(x);
  }

  std::vector<SampleValue> values_;
  std::vector<std::uint32_t> stamps_;
  std::uint32_t generation_ = 0;
  int stride_ = 0;
};

}  // namespace shutter
