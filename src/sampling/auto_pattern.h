#pragma once

#include <memory>

#include "sampling/model_verdicts.h"
#include "sampling/pattern.h"

namespace shutter {

// The commands' default pattern (--pattern auto under --space-time motion): Sobol' points, but
// a moving pixel takes Hammersley's instead where the moving-bar model finds them the more
// accurate for what moves there (sampling/model_verdicts.h), each shaped to motion as its
// pattern is. Hammersley's i/n coordinate is a lattice, which integrates content moving
// along an axis (a fence's pickets) better than Sobol's scrambled points; across an axis, or
// on the slow wheel, Sobol' is the better (docs/sampling.md, The default: auto).
// A still pixel, an instantaneous shutter and the refiners' progressive sets get Sobol's
// points.
class AutoPattern final : public Pattern {
 public:
  // `usual` and `lattice`: Sobol' and Hammersley, each shaped to motion.
  AutoPattern(std::unique_ptr<Pattern> usual, std::unique_ptr<Pattern> lattice);

  std::string name() const override { return "auto"; }
  int dimensions() const override { return 3; }
  PatternTraits traits() const override;
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override {
    return usual_->generate(key, out);
  }
  void generate_pixels(std::span<const std::uint64_t> keys, std::span<SamplePoint> out,
                       std::span<std::size_t> placed) const override {
    usual_->generate_pixels(keys, out, placed);
  }
  std::size_t generate_moving(std::uint64_t key, const PixelMotion& motion,
                              std::span<SamplePoint> out) const override {
    return chosen(out.size(), motion).generate_moving(key, motion, out);
  }
  void generate_moving_pixels(std::span<const std::uint64_t> keys,
                              std::span<const PixelMotion> motions, std::span<SamplePoint> out,
                              std::span<std::size_t> placed) const override;

  // The pattern a pixel of n points moving so takes its points from.
  const Pattern& chosen(std::size_t n, const PixelMotion& motion) const;

 private:
  std::unique_ptr<Pattern> usual_, lattice_;
  ModelVerdicts usual_or_lattice_;
};

}  // namespace shutter
