#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <vector>

#include "core/hash.h"
#include "sampling/slab_shuffles.h"
#include "test_support.h"

namespace shutter {
namespace {

std::vector<std::uint32_t> order_of(const SlabShuffles& shuffles, std::size_t n,
                                    std::uint64_t choice) {
  SplitMix64 rng(choice);
  const SlabShuffles::Order order = shuffles.order(n, choice, rng);
  std::vector<std::uint32_t> slabs(n);
  for (std::uint32_t i = 0; i < n; ++i) slabs[i] = order[i];
  return slabs;
}

TEST(SlabShuffles, EveryOrderIsAPermutation) {
  const SlabShuffles shuffles;
  for (std::size_t n = 1; n <= 300; ++n) {
    for (std::uint64_t c = 0; c < 20; ++c) {
      auto slabs = order_of(shuffles, n, mix64(c * 1000 + n));
      std::sort(slabs.begin(), slabs.end());
      std::vector<std::uint32_t> identity(n);
      std::iota(identity.begin(), identity.end(), 0u);
      ASSERT_EQ(slabs, identity) << "n " << n;
    }
  }
}

// The rotations make every position's slab uniform over the choices, and the pool is large
// enough that pairs of positions, whose statistics set an n-rooks pixel's variance, are as
// uniform as a fresh shuffle's to what 10,000 pixels (a 100 x 100 patch) can tell: for orders of
// 2 to 32, each position's counts and the ordered pairs of the first two positions pass a
// chi-square bound. Pools of 2048/n permutations, at most 256, fail at n = 6, 7 and 9.
TEST(SlabShuffles, PositionsAndPairsAreUniformOverChoices) {
  const SlabShuffles shuffles;
  const std::size_t choices = 10000;
  for (std::size_t n : {2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 12u, 16u, 32u}) {
    std::vector<std::vector<double>> position(n, std::vector<double>(n, 0.0));
    std::vector<double> pair(n * n, 0.0);
    for (std::uint64_t c = 0; c < choices; ++c) {
      const auto slabs = order_of(shuffles, n, mix64(c + 1));
      for (std::size_t i = 0; i < n; ++i) position[i][slabs[i]] += 1;
      pair[slabs[0] * n + slabs[1]] += 1;
    }
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_TRUE(testing::chi_square_passes(position[i], static_cast<double>(choices) / n))
          << "n " << n << " position " << i;
    }
    std::vector<double> distinct_pairs;
    for (std::size_t a = 0; a < n; ++a) {
      EXPECT_EQ(pair[a * n + a], 0.0);  // a permutation never repeats a slab
      for (std::size_t b = 0; b < n; ++b) {
        if (a != b) distinct_pairs.push_back(pair[a * n + b]);
      }
    }
    EXPECT_TRUE(testing::chi_square_passes(
        distinct_pairs, static_cast<double>(choices) / static_cast<double>(n * (n - 1))))
        << "n " << n;
  }
}

// Neighbouring pixels should rarely share an order: a pool of 512 with 16 x 16 rotations holds
// 131,072 orders of 16, so 1,000 choices repeat about 4 by the birthday bound; at most 15 here.
TEST(SlabShuffles, ChoicesRarelyRepeatAnOrder) {
  const SlabShuffles shuffles;
  std::set<std::vector<std::uint32_t>> seen;
  for (std::uint64_t c = 0; c < 1000; ++c) seen.insert(order_of(shuffles, 16, mix64(c + 7)));
  EXPECT_GE(seen.size(), 985u);
}

// strata_each() gives every pixel what strata() gives it alone, on the inline path (all n
// values, n < 6) and off it: short pixels, orders from six on, more pixels than one call of the
// inline path takes, and choices whose fields field_below() rejects. Their fields are 0, which
// it rejects for bounds that do not divide 2^21 (3, 5, 6 and 120 of these), so that their
// values come from the rng.
TEST(SlabShuffles, PixelsAtOnceGetWhatEachGetsAlone) {
  const SlabShuffles shuffles;
  constexpr std::size_t pixels = 70;
  for (std::size_t n = 1; n <= 9; ++n) {
    std::vector<std::uint64_t> draws(pixels * (n + 1));
    SplitMix64 fill(n);
    fill.fill(draws);
    std::vector<std::size_t> placed(pixels, n);
    placed[5] = n - 1;
    placed[66] = 0;
    for (std::size_t p : {3u, 40u, 69u}) {  // fields 0, 1 and 2 in turn
      draws[p * (n + 1) + n] &= ~(std::uint64_t{0x1fffff} << (1 + 21 * (p % 3)));
    }
    const auto rng_of = [](std::size_t p) { return SplitMix64(p * 7 + 1); };
    std::vector<double> together(pixels * n, -1.0), alone(pixels * n, -1.0);
    shuffles.strata_each(draws.data(), placed, n, rng_of, together.data(), 1);
    for (std::size_t p = 0; p < pixels; ++p) {
      const std::uint64_t* own = draws.data() + p * (n + 1);
      SplitMix64 rng = rng_of(p);
      shuffles.strata(own[placed[p]], {own, placed[p]}, 0, rng, alone.data() + p * n, 1);
      for (std::size_t i = 0; i < placed[p]; ++i) {
        ASSERT_EQ(together[p * n + i], alone[p * n + i]) << "n " << n << " pixel " << p;
      }
    }
  }
}

}  // namespace
}  // namespace shutter
