#include "sampling/multi_jittered_pattern.h"

#include <algorithm>

#include "core/vector_clones.h"
#include "sampling/permutation.h"
#include "sampling/strata.h"

namespace shutter {

namespace {

// Cell (i, j) is at j·m + i. Swapping x between the cells of a column (and y within a row) until
// each column's fine x slabs are shuffled is the same as giving each column (and row) a random
// permutation and assigning its slabs to the cells in that order.
template <class CellSlabs>
std::vector<CellSlabs> shuffled_arrangement(std::size_t count, std::uint64_t seed) {
  const Strata s = balanced_strata(count, 2);
  const std::size_t m = s.nx, n = s.ny;
  SplitMix64 rng(seed);
  std::vector<CellSlabs> cells(count);
  std::vector<std::uint64_t> draws;
  std::vector<std::uint32_t> order;
  for (std::size_t i = 0; i < m; ++i) {
    draws.resize(n);
    order.resize(n);
    rng.fill(draws);
    random_permutation(draws, 0, rng, order);
    for (std::size_t j = 0; j < n; ++j) cells[j * m + i].x = order[j];
  }
  for (std::size_t j = 0; j < n; ++j) {
    draws.resize(m);
    order.resize(m);
    rng.fill(draws);
    random_permutation(draws, 0, rng, order);
    for (std::size_t i = 0; i < m; ++i) cells[j * m + i].y = order[i];
  }
  return cells;
}

// x and y of every cell: the arrangement's slabs rotated by c and d, after the first fine slab
// of the cell's column and row in their per-pixel orders, at the cell's places. One flat loop:
// the columns' and rows' first slabs come tiled per cell, since a loop per row of a few cells
// spends as long setting up as computing.
template <class CellSlabs>
SHUTTER_VECTOR_CLONES void place_cells(const CellSlabs* arrangement, std::uint32_t c,
                                       std::uint32_t d, const std::uint32_t* column_first,
                                       const std::uint32_t* row_first, std::uint32_t m,
                                       std::uint32_t n, const std::uint64_t* places,
                                       SamplePoint* out) {
  const std::size_t count = std::size_t{m} * n;
  const double fine = slab_scale(count);  // over the m·n fine slabs of each axis
  for (std::size_t cell = 0; cell < count; ++cell) {
    const std::uint64_t p = places[cell];
    std::uint32_t x = arrangement[cell].x + c, y = arrangement[cell].y + d;
    x = x >= n ? x - n : x;  // branch-free, so the loop vectorises
    y = y >= m ? y - m : y;
    out[cell].x = slab_coordinate(slab_place(column_first[cell] + x, field(p, 0)), fine);
    out[cell].y = slab_coordinate(slab_place(row_first[cell] + y, field(p, 1)), fine);
  }
}

}  // namespace

MultiJitteredPattern::MultiJitteredPattern(int dims)
    : BasicPattern("multi-jittered", dims, {.needs_count = true}),
      arrangements_(SlabShuffles::pool_size, shuffled_arrangement<CellSlabs>) {}

std::size_t MultiJitteredPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t count = out.size();
  const Strata s = balanced_strata(count, 2);
  const auto m = static_cast<std::uint32_t>(s.nx), n = static_cast<std::uint32_t>(s.ny);
  SplitMix64 rng(key);
  // One draw per point (its places within the x, y and t slabs), then one for the arrangement
  // and its rotations, and one each for the orders of the columns, the rows and time.
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  thread_local std::vector<std::uint32_t> firsts;  // of each cell's column, then of its row
  draws.resize(count + 4);
  firsts.resize(2 * count);
  rng.fill(draws);
  const std::span<const std::uint64_t> places(draws.data(), count);
  const std::uint64_t* const choices = draws.data() + count;

  const auto& pool = arrangements_.get(count);
  const CellSlabs* const arrangement = pool[field(choices[0], 0) % pool.size()].data();
  const std::uint32_t c = field_below(field(choices[0], 1), n, rng);
  const std::uint32_t d = field_below(field(choices[0], 2), m, rng);
  // Column i's fine x slabs start at columns[i]·n, row j's fine y slabs at rows[j]·m; cell
  // (i, j) at j·m + i.
  const SlabShuffles::Order columns = columns_.order(m, choices[1], rng);
  const SlabShuffles::Order rows = rows_.order(n, choices[2], rng);
  std::uint32_t* const column_first = firsts.data();
  std::uint32_t* const row_first = firsts.data() + count;
  for (std::uint32_t i = 0; i < m; ++i) column_first[i] = columns[i] * n;
  for (std::size_t cell = m; cell < count; ++cell) column_first[cell] = column_first[cell - m];
  for (std::uint32_t j = 0; j < n; ++j) {
    std::fill_n(row_first + std::size_t{j} * m, m, rows[j] * m);
  }
  place_cells(arrangement, c, d, column_first, row_first, m, n, places.data(), out.data());
  if (dims_ == 3) {
    time_.strata(choices[3], places, 2, rng, &out.data()->t, sizeof(SamplePoint) / sizeof(double));
  } else {
    for (SamplePoint& p : out) p.t = 0;
  }
  return out.size();
}

}  // namespace shutter
