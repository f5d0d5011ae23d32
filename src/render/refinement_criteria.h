#pragma once

#include <cstdint>
#include <span>

#include "render/sample_value.h"

namespace shutter {

// The refinement criteria of the lecture (DESIGN §4), each switchable: when any switched-on
// criterion finds that a group of samples (a square's corners and centre, a pixel's samples
// and its neighbours') disagree, that group is refined.
struct RefinementCriteria {
  // Mitchell's contrast (max − min) / (max + min), per channel, against a threshold per
  // channel (his 0.4, 0.3, 0.6: the eye is most sensitive to green, least to blue).
  bool contrast = true;
  Color contrast_threshold{0.4f, 0.3f, 0.6f};
  // The standard error of the group's mean luminance, s / √n, against a threshold.
  bool variance = false;
  double variance_threshold = 0.01;
  bool object = true;       // the samples hit different objects
  bool signature = true;    // ... or different spokes, pickets or checker cells of one object
  bool trace_hash = false;  // ... or different trace trees (object and signature combined)
};

// What the criteria need to know of a group of samples, gathered one sample at a time and
// mergeable, so a pixel's group can grow without keeping its samples.
class SampleSummary {
 public:
  void add(const SampleValue& s);
  void merge(const SampleSummary& other);
  std::size_t count() const { return count_; }
  bool needs_refinement(const RefinementCriteria& criteria) const;

 private:
  std::size_t count_ = 0;
  Color low_, high_;
  double luminance_sum_ = 0, luminance_squares_ = 0;
  SampleValue first_;
  bool objects_differ_ = false, signatures_differ_ = false, hashes_differ_ = false;
};

inline bool needs_refinement(const RefinementCriteria& criteria,
                             std::span<const SampleValue> samples) {
  SampleSummary summary;
  for (const SampleValue& s : samples) summary.add(s);
  return summary.needs_refinement(criteria);
}

}  // namespace shutter
