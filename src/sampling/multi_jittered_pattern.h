#pragma once

#include <cstdint>

#include "sampling/pattern.h"
#include "sampling/precomputed_sets.h"
#include "sampling/slab_shuffles.h"

namespace shutter {

// Chiu, Shirley and Wang's multi-jittered sampling: jittered on an m × n grid and N-rooks on
// the N = m·n fine rows and columns at once. The canonical arrangement is shuffled by swapping
// x between cells of one column and y between cells of one row, which keeps both properties.
// In 3D, time is an independent N-rooks axis (DESIGN §2).
//
// Shuffling per pixel would cost a permutation per column and row, so a pool of shuffled
// arrangements per N (as many as a SlabShuffles pool holds) is built once (fixed seeds), and a
// pixel takes one with changes that keep both properties: its columns and its rows put in
// pooled random orders (SlabShuffles), every column's fine x slabs rotated by one c and every
// row's fine y slabs by one d, and its own places within the fine slabs. The rotations make
// each point uniform over the square, jointly in x and y: without them a pixel's mean would be
// biased (tests/pattern_test.cpp, PointsPooledOverPixelsAreUniformOverTheCube, catches it).
class MultiJitteredPattern final : public BasicPattern {
 public:
  explicit MultiJitteredPattern(int dims);
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  // A cell's fine slab among the n of its column (x) and among the m of its row (y).
  struct CellSlabs {
    std::uint32_t x, y;
  };
  PrecomputedSets<CellSlabs> arrangements_;
  // Apart, so that each keeps asking its pool for one size (PrecomputedSets' fast path).
  SlabShuffles columns_, rows_, time_;
};

}  // namespace shutter
