#pragma once

#include <cstdint>

#include "sampling/pattern.h"
#include "sampling/precomputed_sets.h"

namespace shutter {

// One point in each cell of an nx × ny (× nt) grid covering the domain (strata.h picks the
// grid), displaced from the cell centre by up to ±extent/2 of the cell in every axis. Three of
// the lecture's methods are this one construction:
//   regular        extent 0: cell centres, the same in every pixel, so it keeps the
//                  interference (moiré, strobing) it is known for;
//   semi-jittered  0 < extent < 1: jitter in strata that do not cover the domain, so clusters
//                  are impossible but a regular residue remains;
//   jittered       extent 1: the strata cover the domain.
// In 3D, space and shutter time are stratified jointly: the K×K×K case of docs/sampling.md.
class StratifiedPattern final : public BasicPattern {
 public:
  StratifiedPattern(std::string name, int dims, double extent);
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;
  // In 3D, an nx × ny × nt grid shaped to the motion (sampling/space_time.h motion_strata).
  void generate_shaped_pixels(std::span<const std::uint64_t> keys, const PixelMotion& motion,
                              std::span<SamplePoint> out,
                              std::span<std::size_t> placed) const override;
  void generate_pixels(std::span<const std::uint64_t> keys, std::span<SamplePoint> out,
                       std::span<std::size_t> placed) const override;

 private:
  std::uint64_t span_;  // half the jitter's width, in 2^-22 of a cell (the .cpp says why)
  // Per n, where each cell's jitter starts in those units: every x, then every y, then t.
  PrecomputedSets<std::uint64_t> starts_;
};

}  // namespace shutter
