#pragma once

#include <optional>

#include "core/color.h"

namespace shutter {

// A pixel's samples as the positive lobe of a filter with negative lobes sees them: the sums
// over the samples of positive weight, and the total of the negative weights.
struct PositiveLobe {
  double sum[3] = {};
  double weight = 0;
  double negative_weight = 0;  // Σ |h| over the samples of negative weight

  void add(const Color& c, double w) {
    if (w < 0) {
      negative_weight -= w;
      return;
    }
    sum[0] += w * c.r;
    sum[1] += w * c.g;
    sum[2] += w * c.b;
    weight += w;
  }
};

// Whether a pixel's estimate is its positive lobe's rather than the full ratio (below): what
// its passes follow too.
inline bool takes_positive_lobe(double weight, const PositiveLobe& lobe, double negative_share) {
  return !(weight > 0 && lobe.negative_weight <= 2 * negative_share * lobe.weight);
}

// The estimate Σ f·h / Σ h from a pixel's full sums, guarded for filters with negative lobes:
// where the samples' negative weights exceed twice the share the filter's negative lobes have
// of its positive lobe (PixelFilter::negative_share), Σ h has lost the positive lobe that keeps
// it away from zero, and the ratio can be anything (docs/design.md, the frame equation). There
// the pixel takes its positive lobe's own ratio, which lies
// within the values sampled. Elsewhere the ratio stands, with its ringing, which then stays
// within (hi - lo) · 2s / (1 - 2s) of the sampled values [lo, hi] for a share s. nullopt when
// no sample has positive weight.
inline std::optional<Color> guarded_estimate(const double sum[3], double weight,
                                             const PositiveLobe& lobe, double negative_share) {
  if (!takes_positive_lobe(weight, lobe, negative_share)) {
    return Color{static_cast<float>(sum[0] / weight), static_cast<float>(sum[1] / weight),
                 static_cast<float>(sum[2] / weight)};
  }
  if (lobe.weight <= 0) return std::nullopt;
  return Color{static_cast<float>(lobe.sum[0] / lobe.weight),
               static_cast<float>(lobe.sum[1] / lobe.weight),
               static_cast<float>(lobe.sum[2] / lobe.weight)};
}

}  // namespace shutter
