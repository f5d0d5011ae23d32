#pragma once

#include "sampling/pattern.h"

namespace shutter {

// Chiu, Shirley and Wang's multi-jittered sampling: jittered on an m × n grid and N-rooks on
// the N = m·n fine rows and columns at once. The canonical arrangement is shuffled by swapping
// x between cells of one column and y between cells of one row, which keeps both properties.
// In 3D, time is an independent N-rooks axis (DESIGN §2).
class MultiJitteredPattern final : public Pattern {
 public:
  explicit MultiJitteredPattern(int dims) : dims_(dims) {}

  std::string name() const override { return "multi-jittered"; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return {.needs_count = true}; }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  int dims_;
};

}  // namespace shutter
