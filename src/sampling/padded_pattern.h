#pragma once

#include <memory>

#include "sampling/pattern.h"
#include "sampling/slab_shuffles.h"

namespace shutter {

// A 2D pattern made 3D by padding (docs/sampling.md): its (x, y) points, and times from an
// independent, shuffled 1D stratification of the shutter (one time in each of n slabs, in random
// order). Space and time are each well stratified, but not jointly: whether that matters on moving
// edges is what the charts compare against joint 3D.
class PaddedPattern final : public Pattern {
 public:
  explicit PaddedPattern(std::unique_ptr<Pattern> spatial) : spatial_(std::move(spatial)) {}

  std::string name() const override { return spatial_->name() + "+padded"; }
  int dimensions() const override { return 3; }
  // The time strata depend on n, so a padded pattern is never progressive.
  PatternTraits traits() const override {
    PatternTraits t = spatial_->traits();
    t.progressive = false;
    t.needs_count = true;
    return t;
  }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;
  void generate_pixels(std::span<const std::uint64_t> keys, std::span<SamplePoint> out,
                       std::span<std::size_t> placed) const override;

 private:
  std::unique_ptr<Pattern> spatial_;
  SlabShuffles shuffles_;
};

}  // namespace shutter
