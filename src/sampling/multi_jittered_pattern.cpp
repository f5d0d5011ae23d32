#include "sampling/multi_jittered_pattern.h"

#include "sampling/permutation.h"
#include "sampling/strata.h"

namespace shutter {

std::size_t MultiJitteredPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const Strata s = balanced_strata(out.size(), 2);
  const std::size_t m = s.nx, n = s.ny, count = out.size();  // m columns, n rows
  SplitMix64 rng(key);
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  thread_local std::vector<std::uint32_t> shuffles, scratch;
  draws.resize(2 * count);
  shuffles.resize(2 * count);
  rng.fill(draws);
  const std::span<const std::uint64_t> first(draws.data(), count),
      second(draws.data() + count, count);
  // Swapping x between the cells of a column (and y within a row) until each column's fine
  // x slabs are shuffled is the same as drawing one permutation per column (and per row) and
  // placing each cell's point in the slab it assigns: one pass over the points, no swaps.
  const std::span<std::uint32_t> column_slabs(shuffles.data(), count);       // column i at i·n
  const std::span<std::uint32_t> row_slabs(shuffles.data() + count, count);  // row j at j·m
  for (std::size_t i = 0; i < m; ++i) {
    random_permutation(first.subspan(i * n, n), 2, rng, column_slabs.subspan(i * n, n));
  }
  for (std::size_t j = 0; j < n; ++j) {
    random_permutation(second.subspan(j * m, m), 2, rng, row_slabs.subspan(j * m, m));
  }
  const double fine = slab_scale(count);  // over the count fine slabs of each axis
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t cell = j * m + i;
      const std::uint64_t d = first[cell];
      // Column i's x is its slab among the n fine ones of the column, row j's y likewise.
      out[cell].x = slab_coordinate(slab_place(i * n + column_slabs[i * n + j], field(d, 0)), fine);
      out[cell].y = slab_coordinate(slab_place(j * m + row_slabs[j * m + i], field(d, 1)), fine);
    }
  }
  if (dims_ == 3) {
    shuffled_strata(second, rng, scratch, &out.data()->t, sizeof(SamplePoint) / sizeof(double));
  } else {
    for (SamplePoint& p : out) p.t = 0;
  }
  return out.size();
}

}  // namespace shutter
