#pragma once

#include "sampling/pattern.h"

namespace shutter {

// One point in each cell of an nx × ny (× nt) grid covering the domain (strata.h picks the
// grid), displaced from the cell centre by up to ±extent/2 of the cell in every axis. Three of
// the lecture's methods are this one construction:
//   regular        extent 0: cell centres, the same in every pixel, so it keeps the
//                  interference (moiré, strobing) it is known for;
//   semi-jittered  0 < extent < 1: jitter in strata that do not cover the domain, so clusters
//                  are impossible but a regular residue remains;
//   jittered       extent 1: the strata cover the domain.
// In 3D, space and shutter time are stratified jointly: the K×K×K case of DESIGN §2.
class StratifiedPattern final : public BasicPattern {
 public:
  StratifiedPattern(std::string name, int dims, double extent)
      : BasicPattern(std::move(name), dims, {.needs_count = true}), extent_(extent) {}
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  double extent_;
};

}  // namespace shutter
