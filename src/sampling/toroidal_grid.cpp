#include "sampling/toroidal_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shutter {

namespace {

double wrapped_delta(double a, double b) {
  double d = std::abs(a - b);
  return d > 0.5 ? 1.0 - d : d;
}

int wrap_index(int i, int n) {
  i %= n;
  return i < 0 ? i + n : i;
}

}  // namespace

ToroidalGrid::ToroidalGrid(int dims, std::size_t expected_points, double time_scale)
    : dims_(dims), time_scale_(time_scale) {
  // About one point per cell; but no more cells than a few thousand per axis.
  const double per_axis =
      std::pow(static_cast<double>(std::max<std::size_t>(expected_points, 1)), 1.0 / dims);
  cells_ = std::clamp(static_cast<int>(per_axis), 1, dims == 2 ? 4096 : 256);
  buckets_.resize(static_cast<std::size_t>(cells_) * cells_ * (dims == 3 ? cells_ : 1));
}

int ToroidalGrid::cell_coordinate(double v) const {
  return std::min(static_cast<int>(v * cells_), cells_ - 1);
}

std::size_t ToroidalGrid::cell_of(int ix, int iy, int it) const {
  return (static_cast<std::size_t>(it) * cells_ + iy) * cells_ + ix;
}

void ToroidalGrid::insert(const SamplePoint& p) {
  const int it = dims_ == 3 ? cell_coordinate(p.t) : 0;
  buckets_[cell_of(cell_coordinate(p.x), cell_coordinate(p.y), it)].push_back(points_.size());
  points_.push_back(p);
}

double ToroidalGrid::distance_squared(const SamplePoint& a, const SamplePoint& b) const {
  const double dx = wrapped_delta(a.x, b.x), dy = wrapped_delta(a.y, b.y);
  const double dt = dims_ == 3 ? wrapped_delta(a.t, b.t) * time_scale_ : 0.0;
  return dx * dx + dy * dy + dt * dt;
}

double ToroidalGrid::nearest_squared(const SamplePoint& p, double give_up) const {
  double best = std::numeric_limits<double>::infinity();
  const int cx = cell_coordinate(p.x), cy = cell_coordinate(p.y);
  const int ct = dims_ == 3 ? cell_coordinate(p.t) : 0;
  const int t_reach = dims_ == 3 ? 1 : 0;
  // Anything in shell r + 1 or beyond is at least r cells away, in the shortest axis.
  const double shortest_axis = dims_ == 3 ? std::min(1.0, time_scale_) : 1.0;
  const double cell = shortest_axis / cells_;
  for (int r = 0;; ++r) {
    if (2 * r + 1 >= cells_) {  // the shell wraps onto itself: scan everything once
      for (const SamplePoint& q : points_) {
        best = std::min(best, distance_squared(p, q));
        if (best < give_up) return best;
      }
      return best;
    }
    for (int dt = -r * t_reach; dt <= r * t_reach; ++dt) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dt)}) != r) continue;
          const auto& bucket =
              buckets_[cell_of(wrap_index(cx + dx, cells_), wrap_index(cy + dy, cells_),
                               dims_ == 3 ? wrap_index(ct + dt, cells_) : 0)];
          for (std::size_t index : bucket) {
            best = std::min(best, distance_squared(p, points_[index]));
            if (best < give_up) return best;
          }
        }
      }
    }
    const double reach = r * cell;
    if (best <= reach * reach) return best;
  }
}

}  // namespace shutter
