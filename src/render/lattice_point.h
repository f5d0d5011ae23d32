#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "render/sample_value.h"

namespace shutter {

// The distinct ids (objects, or signatures, or trace hashes) one lattice point saw over the
// shutter, as a set: two points whose instants met the same spokes compare equal whatever the
// order they met them in. Up to four; a point that saw more compares unequal to every point,
// itself included, so that it always counts as a disagreement.
class IdSet {
 public:
  IdSet() = default;
  explicit IdSet(std::uint32_t id) : ids_{id}, count_(1) {}

  void insert(std::uint32_t id) {
    // Kept sorted by insertion: at most four ids, fewer compares than a sort.
    std::uint8_t at = 0;
    while (at < count_ && ids_[at] < id) ++at;
    if (at < count_ && ids_[at] == id) return;
    if (count_ == ids_.size()) {
      overflowed_ = true;
      return;
    }
    for (std::uint8_t k = count_; k > at; --k) ids_[k] = ids_[k - 1];
    ids_[at] = id;
    ++count_;
  }
  bool operator==(const IdSet& o) const {
    // The slots past count_ stay 0, so the whole arrays compare.
    return !overflowed_ && !o.overflowed_ && count_ == o.count_ && ids_ == o.ids_;
  }

 private:
  std::array<std::uint32_t, 4> ids_{};
  std::uint8_t count_ = 0;
  bool overflowed_ = false;
};

// Where a lattice point lies on the film (pixels) and when its slot 0 looks (the shutter's
// [0, 1)): what its further instants start from.
struct PointPlace {
  double x, y, first_time;
};

// The most instants, and so slots, a lattice point takes.
inline constexpr int max_point_instants = 64;

// What a lattice point's instants saw, once it has more than one: which slots of its cycle
// (render/slot_cycle.h) they fill, one bit a slot, and where in the tile's store their samples
// begin, one place a slot; their integral round the cycle by the trapezoid rule
// (each instant worth half the gaps either side of it); the id sets; which gaps (by their
// first slot) lie between instants that differ by the criteria, and the parts of the shutter
// those of one slot touch; and its place, so that further instants need not recompute it.
struct PointInstants {
  PointPlace place;
  double r = 0, g = 0, b = 0;  // in slots: the mean is this over the cycle's length
  IdSet objects, signatures, trace_hashes;
  std::uint64_t filled = 0, differs = 0;
  std::uint64_t changed_parts = 0;
  std::uint32_t begin = 0;  // where slot 0's sample is in the tile's store

  void add(const SampleValue& v) {
    objects.insert(v.object);
    signatures.insert(v.signature);
    trace_hashes.insert(v.trace_hash);
  }
};

// One point of the corner refiner's lattice: its first instant's sample, and where it has
// taken more, the index of their PointInstants in its tile's store. Kept this small because a
// tile holds a quarter of a million of them and most, under a still shutter all, keep one
// instant.
struct LatticePoint {
  static constexpr std::uint32_t one_instant = std::numeric_limits<std::uint32_t>::max();
  SampleValue first;
  std::uint32_t more = one_instant;
  std::uint16_t queued = 0;  // instants asked for, traced or pending
  std::uint16_t traced = 0;  // instants whose samples have been added
};

}  // namespace shutter
