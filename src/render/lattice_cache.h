#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/dcheck.h"
#include "render/lattice_point.h"

namespace shutter {

// The corner refiner's lattice points within one tile, keyed by lattice position (x, y in
// lattice units relative to the tile's corner, 0..side inclusive), so that a corner shared by
// neighbouring squares, pixels and levels is traced once, and the instants of the points that
// take more than one. Dense, and reset in O(1) by a generation count, because one is reused
// for every tile a thread renders.
class LatticeCache {
 public:
  void reset(int side) {
    const auto needed = static_cast<std::size_t>(side + 1) * (side + 1);
    if (points_.size() < needed) {
      points_.resize(needed);
      stamps_.assign(needed, 0);
      generation_ = 0;
    }
    stride_ = side + 1;
    ++generation_;
    instants_.clear();
  }
  // Marks (x, y) as taken and returns true if it was not yet.
  bool claim(int x, int y) {
    std::uint32_t& stamp = stamps_[index(x, y)];
    if (stamp == generation_) return false;
    stamp = generation_;
    return true;
  }
  // Whether (x, y) has been claimed since the last reset.
  bool claimed(int x, int y) const { return stamps_[index(x, y)] == generation_; }
  // A point claimed since the last reset: any other holds a previous tile's.
  LatticePoint& at(int x, int y) {
    SHUTTER_DCHECK(claimed(x, y));
    return points_[index(x, y)];
  }
  const LatticePoint& at(int x, int y) const {
    SHUTTER_DCHECK(claimed(x, y));
    return points_[index(x, y)];
  }

  // Adds a run of point p's traced instants, in order, to p, which lies at `place`. The sums
  // are kept in a local over the run and stored once: updated in the store, each instant's
  // would wait on the store of the one before, and a point's first sums, stored field by field
  // and read back whole, would stall. Same order of additions, same results.
  void add(LatticePoint& p, std::span<const SampleValue> values, const PointPlace& place) {
    std::size_t k = 0;
    if (p.traced == 0) p.first = values[k++];
    if (k < values.size()) {
      const bool first_run = p.more == LatticePoint::one_instant;
      PointInstants sums;
      if (first_run) {
        sums.place = place;
        sums.add(p.first);
      } else {
        sums = instants_[p.more];
      }
      for (; k < values.size(); ++k) sums.add(values[k]);
      if (first_run) {
        p.more = static_cast<std::uint32_t>(instants_.size());
        instants_.push_back(sums);
      } else {
        instants_[p.more] = sums;
      }
    }
    p.traced = static_cast<std::uint16_t>(p.traced + values.size());
  }
  // Where a point with more than one instant lies.
  const PointPlace& place(const LatticePoint& p) const {
    SHUTTER_DCHECK(p.more != LatticePoint::one_instant);
    return instants_[p.more].place;
  }
  // The point's value: the mean of its instants.
  Color mean(const LatticePoint& p) const {
    if (p.more == LatticePoint::one_instant) return p.first.color;
    const PointInstants& i = instants_[p.more];
    return {static_cast<float>(i.r / p.traced), static_cast<float>(i.g / p.traced),
            static_cast<float>(i.b / p.traced)};
  }
  // Its instants' summary, for the criteria, merged into `into`.
  void merge_instants(const LatticePoint& p, SampleSummary& into) const {
    if (p.more == LatticePoint::one_instant) {
      into.add(p.first);
    } else {
      into.merge(instants_[p.more].seen);
    }
  }
  // The ids it saw, of one kind.
  IdSet ids(const LatticePoint& p, IdSet PointInstants::*kind,
            std::uint32_t SampleValue::*id) const {
    return p.more == LatticePoint::one_instant ? IdSet(p.first.*id) : instants_[p.more].*kind;
  }

 private:
  std::size_t index(int x, int y) const {
    SHUTTER_DCHECK(x >= 0 && x < stride_ && y >= 0 && y < stride_);
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(stride_) +
           static_cast<std::size_t>(x);
  }

  std::vector<LatticePoint> points_;
  std::vector<PointInstants> instants_;
  std::vector<std::uint32_t> stamps_;
  std::uint32_t generation_ = 0;
  int stride_ = 0;
};

}  // namespace shutter
