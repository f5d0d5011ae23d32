#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <string>

#include "core/named_table.h"

#include "core/luminance.h"
#include "render/sample_value.h"

namespace shutter {

// The refinement criteria of the lecture (docs/adaptive.md), each switchable: when any switched-on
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

// A criterion of the table: its name, help line, and the switch it turns on.
struct CriterionEntry {
  std::string name;
  std::string help;
  bool RefinementCriteria::*flag;
};

const NamedTable<CriterionEntry>& criteria();  // --criteria

// The luminance moments of a group of samples, for the standard error of its mean: what the
// variance criterion reads, and all a refining pixel's later samples need to keep.
class LuminanceMoments {
 public:
  void add(const Color& c) {
    const double y = luminance(c);
    sum_ += y;
    squares_ += y * y;
    ++count_;
  }
  void merge(const LuminanceMoments& o) {
    sum_ += o.sum_;
    squares_ += o.squares_;
    count_ += o.count_;
  }
  std::size_t count() const { return count_; }
  // s / √n, for n ≥ 2.
  double standard_error() const;

 private:
  std::size_t count_ = 0;
  double sum_ = 0, squares_ = 0;
};

// What the criteria need to know of a group of samples, gathered one sample at a time and
// mergeable, so a pixel's group can grow without keeping its samples.
// add() and merge() are inline: the progressive refiner calls them for every sample and six
// times per pixel.
class SampleSummary {
 public:
  void add(const SampleValue& s) {
    if (count() == 0) {
      first_ = s;
      low_ = high_ = s.color;
    } else {
      objects_differ_ |= s.object != first_.object;
      signatures_differ_ |= s.signature != first_.signature;
      hashes_differ_ |= s.trace_hash != first_.trace_hash;
      low_ = lower(low_, s.color);
      high_ = upper(high_, s.color);
    }
    luminance_.add(s.color);
  }

  void merge(const SampleSummary& o) {
    if (o.count() == 0) return;
    if (count() == 0) {
      *this = o;
      return;
    }
    objects_differ_ |= o.objects_differ_ || o.first_.object != first_.object;
    signatures_differ_ |= o.signatures_differ_ || o.first_.signature != first_.signature;
    hashes_differ_ |= o.hashes_differ_ || o.first_.trace_hash != first_.trace_hash;
    low_ = lower(low_, o.low_);
    high_ = upper(high_, o.high_);
    luminance_.merge(o.luminance_);
  }

  std::size_t count() const { return luminance_.count(); }
  bool needs_refinement(const RefinementCriteria& criteria) const;

 private:
  static Color lower(const Color& a, const Color& b) {
    return {std::min(a.r, b.r), std::min(a.g, b.g), std::min(a.b, b.b)};
  }
  static Color upper(const Color& a, const Color& b) {
    return {std::max(a.r, b.r), std::max(a.g, b.g), std::max(a.b, b.b)};
  }

  Color low_, high_;
  LuminanceMoments luminance_;
  SampleValue first_;
  bool objects_differ_ = false, signatures_differ_ = false, hashes_differ_ = false;
};

// The criteria on two samples alone: SampleSummary's answer for the pair, without building it.
bool samples_differ(const RefinementCriteria& criteria, const SampleValue& a,
                    const SampleValue& b);

inline bool needs_refinement(const RefinementCriteria& criteria,
                             std::span<const SampleValue> samples) {
  SampleSummary summary;
  for (const SampleValue& s : samples) summary.add(s);
  return summary.needs_refinement(criteria);
}

}  // namespace shutter
