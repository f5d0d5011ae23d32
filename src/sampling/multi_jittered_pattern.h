#pragma once

#include "sampling/pattern.h"

namespace shutter {

// Chiu, Shirley and Wang's multi-jittered sampling: jittered on an m × n grid and N-rooks on
// the N = m·n fine rows and columns at once. The canonical arrangement is shuffled by swapping
// x between cells of one column and y between cells of one row, which keeps both properties.
// In 3D, time is an independent N-rooks axis (DESIGN §2).
class MultiJitteredPattern final : public BasicPattern {
 public:
  explicit MultiJitteredPattern(int dims)
      : BasicPattern("multi-jittered", dims, {.needs_count = true}) {}
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;
};

}  // namespace shutter
