#include "render/refinement_criteria.h"

#include <algorithm>
#include <cmath>

namespace shutter {

namespace {

// Black against black has no contrast; the floor keeps 0/0 out.
bool contrast_exceeds(float low, float high, float threshold) {
  return high - low > threshold * std::max(high + low, 1e-6f);
}

}  // namespace

const NamedTable<CriterionEntry>& criteria() {
  static const NamedTable<CriterionEntry> table(
      "--criteria",
      {{"contrast", "Mitchell's (max - min)/(max + min) per channel against --contrast",
        &RefinementCriteria::contrast},
       {"variance", "standard error of the mean luminance against --variance-threshold",
        &RefinementCriteria::variance},
       {"object", "samples hit different parts", &RefinementCriteria::object},
       {"signature", "different spokes, pickets or checker cells of one part",
        &RefinementCriteria::signature},
       {"trace-hash", "object and signature combined", &RefinementCriteria::trace_hash}});
  return table;
}

double LuminanceMoments::standard_error() const {
  const double n = static_cast<double>(count_);
  const double mean = sum_ / n;
  const double variance = std::max(0.0, (squares_ - n * mean * mean) / (n - 1));
  return std::sqrt(variance / n);
}

bool SampleSummary::needs_refinement(const RefinementCriteria& c) const {
  if (count() < 2) return false;
  if ((c.object && objects_differ_) || (c.signature && signatures_differ_) ||
      (c.trace_hash && hashes_differ_)) {
    return true;
  }
  if (c.contrast && (contrast_exceeds(low_.r, high_.r, c.contrast_threshold.r) ||
                     contrast_exceeds(low_.g, high_.g, c.contrast_threshold.g) ||
                     contrast_exceeds(low_.b, high_.b, c.contrast_threshold.b))) {
    return true;
  }
  return c.variance && luminance_.standard_error() > c.variance_threshold;
}

bool samples_differ(const RefinementCriteria& c, const SampleValue& a, const SampleValue& b) {
  if ((c.object && a.object != b.object) || (c.signature && a.signature != b.signature) ||
      (c.trace_hash && a.trace_hash != b.trace_hash)) {
    return true;
  }
  const auto exceeds = [](float x, float y, float threshold) {
    return contrast_exceeds(std::min(x, y), std::max(x, y), threshold);
  };
  if (c.contrast && (exceeds(a.color.r, b.color.r, c.contrast_threshold.r) ||
                     exceeds(a.color.g, b.color.g, c.contrast_threshold.g) ||
                     exceeds(a.color.b, b.color.b, c.contrast_threshold.b))) {
    return true;
  }
  // Two samples' standard error of the mean is half their difference.
  return c.variance &&
         0.5 * std::abs(luminance(a.color) - luminance(b.color)) > c.variance_threshold;
}

}  // namespace shutter
