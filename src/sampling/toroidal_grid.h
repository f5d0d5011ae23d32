#pragma once

#include <cstddef>
#include <vector>

#include "sampling/sample_point.h"

namespace shutter {

// Points on the unit torus (2D, or 3D with the time axis scaled by time_scale in distances),
// bucketed in a uniform grid so that nearest-neighbour questions look at nearby cells only.
// Dart throwing and best-candidate sampling ask it for every candidate.
class ToroidalGrid {
 public:
  ToroidalGrid(int dims, std::size_t expected_points, double time_scale = 1.0);

  void insert(const SamplePoint& p);
  std::size_t size() const { return points_.size(); }
  const std::vector<SamplePoint>& points() const { return points_; }

  // Squared toroidal distance from p to the nearest point, or a value below `give_up` as soon
  // as one is found that close (the caller only needs to know it lost). Infinity when empty.
  double nearest_squared(const SamplePoint& p, double give_up = 0) const;

  double distance_squared(const SamplePoint& a, const SamplePoint& b) const;

 private:
  std::size_t cell_of(int ix, int iy, int it) const;
  int cell_coordinate(double v) const;

  int dims_;
  int cells_;  // per axis
  double time_scale_;
  std::vector<SamplePoint> points_;
  std::vector<std::vector<std::size_t>> buckets_;
};

}  // namespace shutter
