#pragma once

#include <memory>
#include <vector>

#include "sampling/model_verdicts.h"
#include "sampling/pattern.h"

namespace shutter {

// The commands' default pattern (--pattern auto under --space-time motion): Sobol' points, but
// a moving pixel takes Sobol's, Hammersley's or Halton's, joint or padded, whichever the
// moving-bar model finds the most accurate for what moves there (sampling/model_verdicts.h),
// judged together on the same trials. Hammersley's i/n coordinate is a lattice, which
// integrates content moving along an axis (a fence's pickets) better than Sobol's scrambled
// points; across an axis, or on the slow wheel, Sobol' is the better; Halton's few points
// can be, on the fast wheel (docs/sampling.md, The default: auto). A still pixel, an
// instantaneous shutter and the refiners' progressive sets get Sobol's joint points.
class AutoPattern final : public Pattern {
 public:
  // The candidates, the usual one first: Sobol's joint points, where nothing moves.
  explicit AutoPattern(std::vector<std::unique_ptr<Pattern>> candidates);

  std::string name() const override { return "auto"; }
  int dimensions() const override { return 3; }
  PatternTraits traits() const override;
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override {
    return usual().generate(key, out);
  }
  void generate_pixels(std::span<const std::uint64_t> keys, std::span<SamplePoint> out,
                       std::span<std::size_t> placed) const override {
    usual().generate_pixels(keys, out, placed);
  }
  void generate_moving_pixels(std::span<const std::uint64_t> keys, const PixelMotion& motion,
                              std::span<SamplePoint> out,
                              std::span<std::size_t> placed) const override {
    if (!keys.empty()) chosen(out.size() / keys.size(), motion).generate_pixels(keys, out, placed);
  }

  // The candidate a pixel of n points moving so takes its points from.
  const Pattern& chosen(std::size_t n, const PixelMotion& motion) const;
  const std::vector<std::unique_ptr<Pattern>>& candidates() const { return candidates_; }

 private:
  const Pattern& usual() const { return *candidates_.front(); }

  std::vector<std::unique_ptr<Pattern>> candidates_;
  ModelVerdicts verdicts_;
};

}  // namespace shutter
