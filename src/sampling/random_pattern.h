#pragma once

#include "sampling/pattern.h"

namespace shutter {

// Independent uniform points: the lecture's "random" sampling, with its clusters and noise.
class RandomPattern final : public BasicPattern {
 public:
  explicit RandomPattern(int dims) : BasicPattern("random", dims, {.progressive = true}) {}
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;
};

}  // namespace shutter
