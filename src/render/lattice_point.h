#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

#include "render/refinement_criteria.h"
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
    if (std::find(ids_.begin(), ids_.begin() + count_, id) != ids_.begin() + count_) return;
    if (count_ == ids_.size()) {
      overflowed_ = true;
      return;
    }
    ids_[count_++] = id;
    std::sort(ids_.begin(), ids_.begin() + count_);
  }
  bool operator==(const IdSet& o) const {
    return !overflowed_ && !o.overflowed_ && count_ == o.count_ &&
           std::equal(ids_.begin(), ids_.begin() + count_, o.ids_.begin());
  }

 private:
  std::array<std::uint32_t, 4> ids_{};
  std::size_t count_ = 0;
  bool overflowed_ = false;
};

// What a lattice point's instants saw, once it has more than one: their sums, their summary
// for the criteria, and the id sets.
struct PointInstants {
  double r = 0, g = 0, b = 0;
  SampleSummary seen;
  IdSet objects, signatures, trace_hashes;

  void add(const SampleValue& v) {
    r += v.color.r;
    g += v.color.g;
    b += v.color.b;
    seen.add(v);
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
