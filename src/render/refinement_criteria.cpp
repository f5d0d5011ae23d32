#include "render/refinement_criteria.h"

#include <algorithm>
#include <cmath>

#include "core/luminance.h"

namespace shutter {

namespace {

Color lower(const Color& a, const Color& b) {
  return {std::min(a.r, b.r), std::min(a.g, b.g), std::min(a.b, b.b)};
}
Color upper(const Color& a, const Color& b) {
  return {std::max(a.r, b.r), std::max(a.g, b.g), std::max(a.b, b.b)};
}

// Black against black has no contrast; the floor keeps 0/0 out.
bool contrast_exceeds(float low, float high, float threshold) {
  return high - low > threshold * std::max(high + low, 1e-6f);
}

}  // namespace

void SampleSummary::add(const SampleValue& s) {
  if (count_ == 0) {
    first_ = s;
    low_ = high_ = s.color;
  } else {
    objects_differ_ |= s.object != first_.object;
    signatures_differ_ |= s.signature != first_.signature;
    hashes_differ_ |= s.trace_hash != first_.trace_hash;
    low_ = lower(low_, s.color);
    high_ = upper(high_, s.color);
  }
  const double y = luminance(s.color);
  luminance_sum_ += y;
  luminance_squares_ += y * y;
  ++count_;
}

void SampleSummary::merge(const SampleSummary& o) {
  if (o.count_ == 0) return;
  if (count_ == 0) {
    *this = o;
    return;
  }
  objects_differ_ |= o.objects_differ_ || o.first_.object != first_.object;
  signatures_differ_ |= o.signatures_differ_ || o.first_.signature != first_.signature;
  hashes_differ_ |= o.hashes_differ_ || o.first_.trace_hash != first_.trace_hash;
  low_ = lower(low_, o.low_);
  high_ = upper(high_, o.high_);
  luminance_sum_ += o.luminance_sum_;
  luminance_squares_ += o.luminance_squares_;
  count_ += o.count_;
}

bool SampleSummary::needs_refinement(const RefinementCriteria& c) const {
  if (count_ < 2) return false;
  if ((c.object && objects_differ_) || (c.signature && signatures_differ_) ||
      (c.trace_hash && hashes_differ_)) {
    return true;
  }
  if (c.contrast && (contrast_exceeds(low_.r, high_.r, c.contrast_threshold.r) ||
                     contrast_exceeds(low_.g, high_.g, c.contrast_threshold.g) ||
                     contrast_exceeds(low_.b, high_.b, c.contrast_threshold.b))) {
    return true;
  }
  if (c.variance) {
    const double n = static_cast<double>(count_);
    const double mean = luminance_sum_ / n;
    const double variance = std::max(0.0, (luminance_squares_ - n * mean * mean) / (n - 1));
    if (std::sqrt(variance / n) > c.variance_threshold) return true;
  }
  return false;
}

}  // namespace shutter
