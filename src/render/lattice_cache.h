#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "core/dcheck.h"
#include "render/lattice_point.h"
#include "render/refinement_criteria.h"
#include "render/slot_cycle.h"

namespace shutter {

// The corner refiner's lattice points within one tile, keyed by lattice position (x, y in
// lattice units relative to the tile's corner, 0..side inclusive), so that a corner shared by
// neighbouring squares, pixels and levels is traced once, and the instants of the points that
// take more than one. Dense, and reset in O(1) by a generation count, because one is reused
// for every tile a thread renders.
class LatticeCache {
 public:
  void reset(int side, const SlotCycle& cycle, const RefinementCriteria& criteria) {
    const auto needed = static_cast<std::size_t>(side + 1) * (side + 1);
    if (points_.size() < needed) {
      points_.resize(needed);
      stamps_.assign(needed, 0);
      generation_ = 0;
    }
    stride_ = side + 1;
    ++generation_;
    instants_.clear();
    samples_used_ = 0;
    cycle_ = cycle;
    criteria_ = &criteria;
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

  // Adds a run of point p's traced instants, filling `slots` (none yet filled), to p, which
  // lies at `place`, and judges the gaps they make. Instant 0, in slot 0, is p.first.
  void add(LatticePoint& p, std::span<const SampleValue> values,
           std::span<const std::uint32_t> slots, const PointPlace& place) {
    std::size_t k = 0;
    if (p.traced == 0) p.first = values[k++];
    if (k < values.size()) {
      if (p.more == LatticePoint::one_instant) {
        p.more = static_cast<std::uint32_t>(instants_.size());
        instants_.push_back({.place = place, .filled = 1, .begin = take_slots()});
        instants_.back().add(p.first);
        samples_[instants_.back().begin] = p.first;
      }
      PointInstants& in = instants_[p.more];
      const bool first_more = in.filled == 1;
      for (std::size_t i = k; i < values.size(); ++i) in.add(values[i]);
      const std::uint64_t added = insert(in, values.subspan(k), slots.subspan(k));
      if (first_more || !judge_halvings(in, added)) judge_all(in);
      judge_parts(in);
    }
    p.traced = static_cast<std::uint16_t>(p.traced + values.size());
  }
  // The sample of the instant in `slot` of a point with more than one.
  const SampleValue& sample(const PointInstants& in, std::uint32_t slot) const {
    return samples_[in.begin + slot];
  }
  const PointInstants& instants(const LatticePoint& p) const {
    SHUTTER_DCHECK(p.more != LatticePoint::one_instant);
    return instants_[p.more];
  }
  // The point's value: the mean of its instants over the shutter.
  Color mean(const LatticePoint& p) const {
    if (p.more == LatticePoint::one_instant) return p.first.color;
    const PointInstants& i = instants_[p.more];
    const auto slots = static_cast<double>(cycle_.slots());
    return {static_cast<float>(i.r / slots), static_cast<float>(i.g / slots),
            static_cast<float>(i.b / slots)};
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

  // Room for a point's samples, one place a slot, so that neighbours in time lie together:
  // where it starts. The store is kept between tiles and frames, so that it is written once,
  // not cleared for each.
  std::uint32_t take_slots() {
    const auto begin = static_cast<std::uint32_t>(samples_used_);
    samples_used_ += static_cast<std::size_t>(cycle_.slots());
    if (samples_.size() < samples_used_) {
      samples_.resize(std::max(samples_used_, 2 * samples_.size()));
    }
    return begin;
  }
  // Puts the new instants' samples in their slots, and returns those slots.
  std::uint64_t insert(PointInstants& in, std::span<const SampleValue> values,
                       std::span<const std::uint32_t> slots) {
    std::uint64_t added = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      SHUTTER_DCHECK(!((in.filled >> slots[i]) & 1));
      added |= std::uint64_t{1} << slots[i];
      samples_[in.begin + slots[i]] = values[i];
    }
    in.filled |= added;
    return added;
  }
  bool differ(const PointInstants& in, std::uint32_t a, std::uint32_t b) const {
    return samples_differ(*criteria_, sample(in, a), sample(in, b));
  }
  // Where each new instant halves a gap between two old ones: the gap's trapezoid turns from
  // g(a + b)/2 into g(a + 2m + b)/4, and its one judgement into two. False, changing nothing,
  // if two new instants are neighbours.
  bool judge_halvings(PointInstants& in, std::uint64_t added) const {
    for (std::uint64_t left = added; left; left &= left - 1) {
      const auto slot = static_cast<std::uint32_t>(std::countr_zero(left));
      if (((added >> cycle_.previous(in.filled, slot)) & 1) ||
          ((added >> cycle_.next(in.filled, slot)) & 1)) {
        return false;
      }
    }
    for (std::uint64_t left = added; left; left &= left - 1) {
      const auto m = static_cast<std::uint32_t>(std::countr_zero(left));
      const std::uint32_t a = cycle_.previous(in.filled, m), b = cycle_.next(in.filled, m);
      const Color &ca = sample(in, a).color, &cm = sample(in, m).color, &cb = sample(in, b).color;
      const double quarter = 0.25 * cycle_.gap(a, b);
      in.r += quarter * (2.0 * cm.r - ca.r - cb.r);
      in.g += quarter * (2.0 * cm.g - ca.g - cb.g);
      in.b += quarter * (2.0 * cm.b - ca.b - cb.b);
      in.differs &= ~(std::uint64_t{1} << a);
      in.differs |= std::uint64_t{differ(in, a, m)} << a | std::uint64_t{differ(in, m, b)} << m;
    }
    return true;
  }
  // The trapezoid rule and the judgements afresh, round the whole cycle.
  void judge_all(PointInstants& in) const {
    double r = 0, g = 0, b = 0;
    in.differs = 0;
    for (std::uint64_t left = in.filled; left; left &= left - 1) {
      const auto slot = static_cast<std::uint32_t>(std::countr_zero(left));
      const std::uint32_t before = cycle_.previous(in.filled, slot);
      const std::uint32_t after = cycle_.next(in.filled, slot);
      const double weight = 0.5 * (cycle_.gap(before, slot) + cycle_.gap(slot, after));
      const Color& c = sample(in, slot).color;
      r += weight * c.r;
      g += weight * c.g;
      b += weight * c.b;
      in.differs |= std::uint64_t{differ(in, slot, after)} << slot;
    }
    in.r = r, in.g = g, in.b = b;
  }
  // The parts of the shutter over which its instants saw a change, found to the slot: the
  // differing gaps of one slot.
  void judge_parts(PointInstants& in) const {
    in.changed_parts =
        cycle_.parts_of(in.place.first_time, in.differs & ~cycle_.open_starts(in.filled));
  }

  std::vector<LatticePoint> points_;
  std::vector<PointInstants> instants_;
  std::vector<SampleValue> samples_;
  std::size_t samples_used_ = 0;
  std::vector<std::uint32_t> stamps_;
  std::uint32_t generation_ = 0;
  int stride_ = 0;
  SlotCycle cycle_{1};
  const RefinementCriteria* criteria_ = nullptr;
};

}  // namespace shutter
