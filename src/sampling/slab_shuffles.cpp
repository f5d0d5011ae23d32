#include "sampling/slab_shuffles.h"

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>
#include <vector>

#include "core/vector_clones.h"
#include "sampling/permutation.h"
#include "sampling/point_lanes.h"
#include "sampling/slab_coordinates.h"

namespace shutter {

namespace {

// A uniformly random permutation followed by itself, so that the n entries from any position r
// on are one contiguous read.
std::vector<std::uint32_t> twice_over_permutation(std::size_t n, std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<std::uint32_t> twice = random_permutation(n, rng);
  twice.resize(2 * n);
  std::copy_n(twice.begin(), n, twice.begin() + static_cast<std::ptrdiff_t>(n));
  return twice;
}

// Below six slabs a pool of random permutations would favour some of the few there are (24 of
// four), so a pixel picks among all of them: every permutation of n, each followed by itself,
// one after another.
constexpr std::size_t enumerated_below = 6;

struct EnumeratedPermutations {
  std::vector<std::uint32_t> twice_over;
  std::uint32_t count = 0;  // n!, kept so that a pixel's pick is no division
};

const EnumeratedPermutations& every_permutation_twice_over(std::size_t n) {
  static const auto tables = [] {
    std::array<EnumeratedPermutations, enumerated_below> t;
    for (std::size_t k = 1; k < enumerated_below; ++k) {
      std::vector<std::uint32_t> p(k);
      std::iota(p.begin(), p.end(), 0u);
      do {
        for (int twice = 0; twice < 2; ++twice) {
          t[k].twice_over.insert(t[k].twice_over.end(), p.begin(), p.end());
        }
        ++t[k].count;
      } while (std::next_permutation(p.begin(), p.end()));
    }
    return t;
  }();
  return tables[n];
}

void write_strata_scalar(SlabShuffles::Order slabs, const std::uint64_t* places, int place_field,
                         std::uint32_t n, double scale, double* out, std::size_t stride) {
  for (std::uint32_t i = 0; i < n; ++i) {
    out[i * stride] = slab_coordinate(slab_place(slabs[i], field(places[i], place_field)), scale);
  }
}

SHUTTER_VECTOR_CLONES
void write_strata(SlabShuffles::Order slabs, const std::uint64_t* places, int place_field,
                  std::uint32_t n, double* out, std::size_t stride) {
  write_strata_scalar(slabs, places, place_field, n, slab_scale(n), out, stride);
}

// A few slabs are no loop to vectorise: the call through the clones' dispatch, and a division
// for the scale, would cost more than the writes.
constexpr std::uint32_t few_slabs = 8;
constexpr auto few_slab_scales = [] {
  std::array<double, few_slabs + 1> scales{};
  for (std::uint32_t n = 1; n <= few_slabs; ++n) scales[n] = slab_scale(n);
  return scales;
}();

// The n values of one order, in whichever loop is the faster for n.
void write_slabs(SlabShuffles::Order slabs, const std::uint64_t* places, int place_field,
                 std::uint32_t n, double* out, std::size_t stride) {
  if (n <= few_slabs) {
    write_strata_scalar(slabs, places, place_field, n, few_slab_scales[n], out, stride);
  } else {
    write_strata(slabs, places, place_field, n, out, stride);
  }
}

// write_strata_scalar() for N ≤ 4 values, slab i being rotated[i] + s wrapped below N, in
// lanes: integer operations, then the same exact conversion and one multiplication, so the
// same bits. The lanes past N are unused.
template <std::uint32_t N>
void write_strata_in_lanes(const std::uint32_t* rotated, std::uint32_t s,
                           const std::uint64_t* places, double scale, double* out,
                           std::size_t stride) {
  static_assert(N <= 4);
  FourSlabs slab{};
  FourWords place{};
  for (std::uint32_t i = 0; i < N; ++i) {
    slab[i] = rotated[i];
    place[i] = places[i];
  }
  slab += s;
  slab = slab >= N ? slab - N : slab;
  const FourWords packed =
      __builtin_convertvector(slab, FourWords) << field_bits | lane_fields(place, 0);
  const FourDoubles values = lane_coordinates<FourDoubles>(packed, scale);
  for (std::uint32_t i = 0; i < N; ++i) out[i * stride] = values[i];
}

// A pixel's rotation r and slab shift s of n slabs from its choice's fields 1 and 2, as
// field_below() makes them uniform in [0, n), with no rng: `unsure` where either field falls
// where field_below() may reject it, and then only field_below() decides.
struct Shifts {
  std::uint32_t r, s;
  bool unsure;
};
Shifts shifts_of(std::uint64_t choice, std::uint32_t n) {
  constexpr std::uint64_t low = (std::uint64_t{1} << field_bits) - 1;
  const std::uint64_t r = std::uint64_t{field(choice, 1)} * n;
  const std::uint64_t s = std::uint64_t{field(choice, 2)} * n;
  return {static_cast<std::uint32_t>(r >> field_bits), static_cast<std::uint32_t>(s >> field_bits),
          (r & low) < n || (s & low) < n};
}

// strata() for pixels of exactly N < enumerated_below values each, one pixel after another:
// field_below() inline on each field, with no rng, and a pixel left (its bit set in the
// result) wherever a field falls where field_below() may reject it.
template <std::uint32_t N>
std::uint64_t few_strata_each(const std::uint64_t* draws, std::size_t pixels, double* out,
                              std::size_t stride) {
  constexpr std::uint64_t low = (std::uint64_t{1} << field_bits) - 1;
  const EnumeratedPermutations& all = every_permutation_twice_over(N);
  const double scale = few_slab_scales[N];
  std::uint64_t left = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    const std::uint64_t* own = draws + p * (N + 1);
    const std::uint64_t choice = own[N];
    const Shifts shifts = shifts_of(choice, N);
    const std::uint64_t pick = std::uint64_t{field(choice, 0)} * all.count;
    left |= std::uint64_t{shifts.unsure || (pick & low) < all.count} << p;
    const std::uint32_t* rotated = all.twice_over.data() + 2 * N * (pick >> field_bits) + shifts.r;
    if constexpr (N <= 4) {
      write_strata_in_lanes<N>(rotated, shifts.s, own, scale, out + p * N * stride, stride);
    } else {
      write_strata_scalar({rotated, shifts.s, N}, own, 0, N, scale, out + p * N * stride, stride);
    }
  }
  return left;
}

// The same for pixels of n ≥ enumerated_below values, from the pool of n's permutations: its
// field 0 picks one by its low bits, which needs no rejection (the pool's size is a power of
// two, so they are the remainder order() takes).
std::uint64_t pooled_strata_each(const PrecomputedSets<std::uint32_t>::Pool& pool,
                                 const std::uint64_t* draws, std::size_t pixels, std::uint32_t n,
                                 double* out, std::size_t stride) {
  const std::size_t pick_mask = pool.size() - 1;
  std::uint64_t left = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    const std::uint64_t* own = draws + p * (n + 1);
    const Shifts shifts = shifts_of(own[n], n);
    left |= std::uint64_t{shifts.unsure} << p;
    write_slabs({pool[field(own[n], 0) & pick_mask].data() + shifts.r, shifts.s, n}, own, 0, n,
                out + p * n * stride, stride);
  }
  return left;
}

}  // namespace

SlabShuffles::SlabShuffles() : pool_(pool_size, twice_over_permutation) {}

std::size_t SlabShuffles::pool_size(std::size_t n) {
  return std::clamp<std::size_t>(std::bit_ceil(8192 / std::max<std::size_t>(n, 1)), 8, 1024);
}

SlabShuffles::Order SlabShuffles::order(std::size_t n, std::uint64_t choice,
                                        SplitMix64& rng) const {
  const auto count = static_cast<std::uint32_t>(n);
  if (count == 0) return {nullptr, 0, 0};
  const std::uint32_t r = field_below(field(choice, 1), count, rng);
  const std::uint32_t s = field_below(field(choice, 2), count, rng);
  if (n < enumerated_below) {
    const auto& all = every_permutation_twice_over(n);
    return {all.twice_over.data() + 2 * n * field_below(field(choice, 0), all.count, rng) + r, s,
            count};
  }
  const auto& pool = pool_.get(n);
  return {pool[field(choice, 0) % pool.size()].data() + r, s, count};
}

void SlabShuffles::strata(std::uint64_t choice, std::span<const std::uint64_t> places,
                          int place_field, SplitMix64& rng, double* out,
                          std::size_t stride) const {
  const auto n = static_cast<std::uint32_t>(places.size());
  write_slabs(order(n, choice, rng), places.data(), place_field, n, out, stride);
}

std::uint64_t SlabShuffles::full_strata_each(const std::uint64_t* draws, std::size_t count,
                                             std::size_t n, double* out, std::size_t stride) const {
  if (n == 0) return 0;  // nothing to write
  switch (n) {
    case 1:
      return few_strata_each<1>(draws, count, out, stride);
    case 2:
      return few_strata_each<2>(draws, count, out, stride);
    case 3:
      return few_strata_each<3>(draws, count, out, stride);
    case 4:
      return few_strata_each<4>(draws, count, out, stride);
    case 5:
      return few_strata_each<5>(draws, count, out, stride);
    default:
      return pooled_strata_each(pool_.get(n), draws, count, static_cast<std::uint32_t>(n), out,
                                stride);
  }
}

}  // namespace shutter
