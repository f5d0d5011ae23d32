#pragma once

#include <cstdint>

#include "sampling/pattern.h"
#include "sampling/precomputed_sets.h"
#include "sampling/slab_shuffles.h"

namespace shutter {

// Chiu, Shirley and Wang's multi-jittered sampling: jittered on an m × n grid and N-rooks on
// the N = m·n fine rows and columns at once. The canonical arrangement is shuffled by swapping
// x between cells of one column and y between cells of one row, which keeps both properties.
// In 3D, time is an independent N-rooks axis (docs/sampling.md).
//
// Shuffling per pixel would cost a permutation per column and row, so a pool of shuffled
// arrangements per N (as many as a SlabShuffles pool holds) is built once (fixed seeds), and a
// pixel takes one with changes that keep both properties: its columns rotated by a whole
// columns and its rows by b rows, every column's fine x slabs rotated by one c and every row's
// fine y slabs by one d, and its own places within the fine slabs. The fine rotations make
// each point uniform within its cell, jointly in x and y: without them a pixel's mean would be
// biased (tests/pattern_test.cpp, PointsPooledOverPixelsAreUniformOverTheCube, catches it).
class MultiJitteredPattern final : public BasicPattern {
 public:
  explicit MultiJitteredPattern(int dims);
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

  // A cell of an arrangement: the first fine x slab of its column and its fine slab among the
  // n of the column, the first fine y slab of its row and its fine slab among the m of the row.
  struct Cell {
    std::uint32_t column_first, x, row_first, y;
  };

 private:
  PrecomputedSets<Cell> arrangements_;
  SlabShuffles time_;
};

}  // namespace shutter
