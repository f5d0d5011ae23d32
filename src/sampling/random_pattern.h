#pragma once

#include "sampling/pattern.h"

namespace shutter {

// Independent uniform points: the lecture's "random" sampling, with its clusters and noise.
class RandomPattern final : public Pattern {
 public:
  explicit RandomPattern(int dims) : dims_(dims) {}

  std::string name() const override { return "random"; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return {.progressive = true}; }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  int dims_;
};

}  // namespace shutter
