#include "sampling/multi_jittered_pattern.h"

#include "core/vector_clones.h"
#include "sampling/permutation.h"
#include "sampling/slab_coordinates.h"
#include "sampling/strata.h"

namespace shutter {

namespace {

// Cell (i, j) is at j·m + i. Swapping x between the cells of a column (and y within a row) until
// each column's fine x slabs are shuffled is the same as giving each column (and row) a random
// permutation and assigning its slabs to the cells in that order.
std::vector<MultiJitteredPattern::Cell> shuffled_arrangement(std::size_t count,
                                                             std::uint64_t seed) {
  const Strata s = balanced_strata(count, 2);
  const std::size_t m = s.nx, n = s.ny;
  SplitMix64 rng(seed);
  std::vector<MultiJitteredPattern::Cell> cells(count);
  for (std::size_t i = 0; i < m; ++i) {
    const auto order = random_permutation(n, rng);
    for (std::size_t j = 0; j < n; ++j) {
      cells[j * m + i].column_first = static_cast<std::uint32_t>(i * n);
      cells[j * m + i].x = order[j];
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    const auto order = random_permutation(m, rng);
    for (std::size_t i = 0; i < m; ++i) {
      cells[j * m + i].row_first = static_cast<std::uint32_t>(j * m);
      cells[j * m + i].y = order[i];
    }
  }
  return cells;
}

// Every cell's point: its column moved on by a·n fine slabs and its row by b·m (wrapped over
// the count), its slabs within them by c and d, at the cell's places.
SHUTTER_VECTOR_CLONES void place_cells(const MultiJitteredPattern::Cell* cells,
                                       std::uint32_t a, std::uint32_t b, std::uint32_t c,
                                       std::uint32_t d, std::uint32_t m, std::uint32_t n,
                                       const std::uint64_t* places, SamplePoint* out) {
  const std::uint32_t count = m * n;
  const double fine = slab_scale(count);  // over the m·n fine slabs of each axis
  const std::uint32_t column_shift = a * n, row_shift = b * m;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint64_t p = places[k];
    // All branch-free, so that the loop vectorises.
    std::uint32_t column = cells[k].column_first + column_shift, x = cells[k].x + c;
    std::uint32_t row = cells[k].row_first + row_shift, y = cells[k].y + d;
    column = column >= count ? column - count : column;
    row = row >= count ? row - count : row;
    x = x >= n ? x - n : x;
    y = y >= m ? y - m : y;
    out[k].x = slab_coordinate(slab_place(column + x, field(p, 0)), fine);
    out[k].y = slab_coordinate(slab_place(row + y, field(p, 1)), fine);
  }
}

}  // namespace

MultiJitteredPattern::MultiJitteredPattern(int dims)
    : BasicPattern("multi-jittered", dims, {.needs_count = true}),
      arrangements_(SlabShuffles::pool_size, shuffled_arrangement) {}

std::size_t MultiJitteredPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t count = out.size();
  const Strata s = balanced_strata(count, 2);
  const auto m = static_cast<std::uint32_t>(s.nx), n = static_cast<std::uint32_t>(s.ny);
  SplitMix64 rng(key);
  // One draw per point (its places within the x, y and t slabs), then one for the arrangement
  // and its fine rotations, one for its column and row rotations, and one for time's order.
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  draws.resize(count + 3);
  rng.fill(draws);
  const std::span<const std::uint64_t> places(draws.data(), count);
  const std::uint64_t* const choices = draws.data() + count;

  const auto& pool = arrangements_.get(count);
  const Cell* const cells = pool[field(choices[0], 0) % pool.size()].data();
  const std::uint32_t c = field_below(field(choices[0], 1), n, rng);
  const std::uint32_t d = field_below(field(choices[0], 2), m, rng);
  const std::uint32_t a = field_below(field(choices[1], 0), m, rng);
  const std::uint32_t b = field_below(field(choices[1], 1), n, rng);
  place_cells(cells, a, b, c, d, m, n, places.data(), out.data());
  if (dims_ == 3) {
    time_.strata(choices[2], places, 2, rng, &out.data()->t, sizeof(SamplePoint) / sizeof(double));
  } else {
    for (SamplePoint& p : out) p.t = 0;
  }
  return out.size();
}

}  // namespace shutter
