#pragma once

#include "sampling/pattern.h"

namespace shutter {

// One uniform point in each cell of an nx × ny (× nt) grid covering the domain (strata.h picks
// the grid). In 3D this stratifies space and shutter time jointly: the K×K×K case of DESIGN §2.
class JitteredPattern final : public Pattern {
 public:
  explicit JitteredPattern(int dims) : dims_(dims) {}

  std::string name() const override { return "jittered"; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return {.needs_count = true}; }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  int dims_;
};

}  // namespace shutter
