#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/mapped_allocator.h"
#include "sampling/moving_bar.h"
#include "sampling/pattern.h"

namespace shutter {

// The points of the first `count` pixels of the moving-bar model's fixed sequence
// (fixed_pixel_points), drawn once so that a judge of many bars (sampling/model_verdicts.h)
// does not draw them again for each. Point j of pixel k (j < placed[k]) is (x, y, t)[j·count +
// k]: each coordinate an array of its own, point by point, so that judging a run of trials is
// one loop over the run per point, the same operations in every lane.
struct TrialPoints {
  std::size_t n = 0, count = 0;
  // Kept for the run, each in a mapping of its own (core/mapped_allocator.h).
  std::vector<double, MappedAllocator<double>> x, y, t;
  std::vector<std::size_t, MappedAllocator<std::size_t>> placed;
};
TrialPoints fixed_trial_points(const Pattern& pattern, std::size_t n, std::size_t count);

// A run of trials' bars, each parameter an array of its own, as TrialPoints keeps coordinates:
// built once to judge several candidates' points on them. A lane of one bar holds period 1,
// whose result it does not take.
class BarColumns {
 public:
  enum Column { c, s, v, start, width, period, per_period, repeated, exact, columns };
  explicit BarColumns(std::span<const BarTrial> trials);
  std::size_t size() const { return count_; }
  const double* operator[](Column column) const { return values_.data() + column * count_; }

 private:
  double* at(Column column) { return values_.data() + column * count_; }
  std::size_t count_;
  std::vector<double> values_;
};

// moving_bar_squared_errors() on points drawn before: bar k judged on pixel first + k's, to the
// same bits.
std::vector<double> moving_bar_squared_errors(const TrialPoints& points, const BarColumns& bars,
                                              std::size_t first);

}  // namespace shutter
