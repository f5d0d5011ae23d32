#include "sampling/slab_shuffles.h"

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>
#include <vector>

#include "core/vector_clones.h"
#include "sampling/permutation.h"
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
  const SlabShuffles::Order slabs = order(n, choice, rng);
  if (n <= few_slabs) {
    write_strata_scalar(slabs, places.data(), place_field, n, few_slab_scales[n], out, stride);
  } else {
    write_strata(slabs, places.data(), place_field, n, out, stride);
  }
}

}  // namespace shutter
