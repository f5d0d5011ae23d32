#pragma once

#include <algorithm>
#include <cstdint>
#include <span>

#include "core/split_mix64.h"
#include "sampling/draw_fields.h"
#include "sampling/precomputed_sets.h"

namespace shutter {

// Random orders of n equal slabs for the per-pixel Latin-hypercube axes (n-rooks, multi-jittered,
// padded time). A Fisher–Yates shuffle per pixel is a chain of dependent steps, as slow as
// tracing a tenth of the pixel's rays; instead a pool of uniformly random permutations per n is
// built once (fixed seeds), and a pixel takes one of them rotated in position by r and in slab
// by s, both uniform in [0, n): the pooled Latin hypercube toroidally shifted by whole slabs, the
// lecture's reuse of precomputed sets. Every point stays uniform over its axis, each slab still
// holds one point, and a pixel's places within the slabs are its own, so no two pixels repeat
// each other. The pool is large enough (8192/n permutations, at least 8) that pairs of
// positions are as uniform as a fresh shuffle's over a 100 x 100 patch of pixels, whose pair
// statistics are what sets an n-rooks pixel's variance (tests/slab_shuffles_test.cpp); below
// six slabs a pixel picks among all the permutations there are.
class SlabShuffles {
 public:
  SlabShuffles();

  // How many permutations (or other per-pixel arrangements) a pool of size n holds: 8192/n
  // rounded up to a power of two (so that a field's low bits pick one), between 8 and 1024.
  // What matters is the pool's count of entries and rotations, n times this, and a pool stays
  // at 64 KB up to n = 1024, in a core's cache beside the scene.
  static std::size_t pool_size(std::size_t n);

  // An order of n slabs: a pooled permutation rotated in position by r and in slab by s.
  class Order {
   public:
    Order(const std::uint32_t* rotated, std::uint32_t s, std::uint32_t n)
        : rotated_(rotated), s_(s), n_(n) {}
    // The slab in position i < n; branch-free, so loops over it vectorise.
    std::uint32_t operator[](std::uint32_t i) const {
      const std::uint32_t shifted = rotated_[i] + s_;
      return shifted >= n_ ? shifted - n_ : shifted;
    }

   private:
    const std::uint32_t* rotated_;
    std::uint32_t s_, n_;
  };

  // The order of 0..n-1 that the three fields of `choice` pick (the pool entry, r and s); rng
  // supplies the rare replacement of a rejected field.
  Order order(std::size_t n, std::uint64_t choice, SplitMix64& rng) const;

  // n values, one uniformly placed in each of n equal slabs of [0,1), in the order `choice`
  // picks, written to out[0], out[stride], ...; value i's place within its slab is field
  // `place_field` of places[i] (n = places.size()).
  void strata(std::uint64_t choice, std::span<const std::uint64_t> places, int place_field,
              SplitMix64& rng, double* out, std::size_t stride) const;

  // strata() for several pixels of up to n values each, as a per-pixel pattern draws them:
  // pixel p's draws are draws[p(n+1), (p+1)(n+1)), its places the first placed[p] and its
  // choice the next, and its values go to out + p·n·stride on; rng_of(p) makes its rng, asked
  // only where a field is rejected. Pixels of all n values take an inline path.
  template <class RngOf>
  void strata_each(const std::uint64_t* draws, std::span<const std::size_t> placed, std::size_t n,
                   const RngOf& rng_of, double* out, std::size_t stride) const {
    for (std::size_t first = 0; first < placed.size(); first += most_at_once) {
      const std::size_t count = std::min(most_at_once, placed.size() - first);
      const std::uint64_t left =
          full_strata_each(draws + first * (n + 1), count, n, out + first * n * stride, stride);
      for (std::size_t p = first; p < first + count; ++p) {
        const std::size_t m = placed[p];
        if (m == n && !(left >> (p - first) & 1)) continue;
        const std::uint64_t* own = draws + p * (n + 1);
        SplitMix64 rng = rng_of(p);
        strata(own[m], {own, m}, 0, rng, out + p * n * stride, stride);
      }
    }
  }

 private:
  // The pixels full_strata_each() takes at once: one bit each in what it returns.
  static constexpr std::size_t most_at_once = 64;
  // strata() for pixels p < count of n values each, field 0 of draws[p(n+1), p(n+1)+n) their
  // places and draws[p(n+1)+n] their choice, written from out + p·n·stride; each only where no
  // field needs the rng. Returns the pixels it leaves (bit p set) for strata(); it writes all n
  // values of every pixel, whatever it leaves.
  std::uint64_t full_strata_each(const std::uint64_t* draws, std::size_t count, std::size_t n,
                                 double* out, std::size_t stride) const;

  PrecomputedSets<std::uint32_t> pool_;  // each permutation written twice over
};

}  // namespace shutter
