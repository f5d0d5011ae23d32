#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "core/error.h"
#include "core/hash.h"
#include "sampling/pattern_factory.h"
#include "sampling/strata.h"
#include "test_support.h"

namespace shutter {
namespace {

std::vector<SamplePoint> points_of(const Pattern& p, std::size_t n, std::uint64_t key) {
  std::vector<SamplePoint> out(n);
  EXPECT_EQ(p.generate(key, out), n) << p.name();
  return out;
}

struct Variant {
  std::string name;
  int dims;
  bool padded;
  friend void PrintTo(const Variant& v, std::ostream* os) {
    *os << v.name << " " << v.dims << "D" << (v.padded ? " padded" : "");
  }
};

std::string variant_name(const ::testing::TestParamInfo<Variant>& info) {
  std::string s = info.param.name + "_" + std::to_string(info.param.dims) + "d" +
                  (info.param.padded ? "_padded" : "");
  for (char& c : s) c = c == '-' ? '_' : c;
  return s;
}

std::vector<Variant> every_variant() {
  std::vector<Variant> v;
  for (const auto& name : patterns().names()) {
    v.push_back({name, 2, false});
    v.push_back({name, 3, false});
    v.push_back({name, 3, true});
  }
  return v;
}

class EveryPattern : public ::testing::TestWithParam<Variant> {
 protected:
  std::unique_ptr<Pattern> pattern =
      make_pattern({.name = GetParam().name,
                    .dims = GetParam().dims,
                    .space_time = GetParam().padded ? SpaceTime::Padded : SpaceTime::Cube});
};

TEST_P(EveryPattern, PointsLieInTheUnitCube) {
  EXPECT_EQ(pattern->dimensions(), GetParam().dims);
  for (std::size_t n : {1u, 7u, 16u, 64u, 100u}) {
    std::vector<SamplePoint> out(n);
    const std::size_t placed = pattern->generate(pixel_key(1, 2, 3, 4), out);
    EXPECT_EQ(placed, n) << "n " << n;  // every pattern places these modest counts
    for (const SamplePoint& p : out) {
      EXPECT_GE(p.x, 0.0);
      EXPECT_LT(p.x, 1.0);
      EXPECT_GE(p.y, 0.0);
      EXPECT_LT(p.y, 1.0);
      EXPECT_GE(p.t, 0.0);
      EXPECT_LT(p.t, 1.0);
      if (GetParam().dims == 2) {
        EXPECT_EQ(p.t, 0.0);
      }
    }
  }
}

TEST_P(EveryPattern, SameKeyGivesSamePointsAndOtherPixelsDiffer) {
  const auto a = points_of(*pattern, 64, pixel_key(7, 0, 10, 10));
  EXPECT_EQ(a, points_of(*pattern, 64, pixel_key(7, 0, 10, 10)));
  for (auto key : {pixel_key(7, 0, 11, 10), pixel_key(7, 0, 10, 11), pixel_key(7, 1, 10, 10),
                   pixel_key(8, 0, 10, 10)}) {
    const auto b = points_of(*pattern, 64, key);
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i) same += a[i].x == b[i].x && a[i].y == b[i].y;
    // The regular lattice is the same in every pixel by design: that is its interference.
    if (GetParam().name == "regular") {
      EXPECT_EQ(same, a.size());
    } else {
      EXPECT_EQ(same, 0u);
    }
  }
}

// The renderer asks for a packet of pixels at once; every pixel must get exactly the points it
// gets alone, whatever n (tails shorter than a vector included).
TEST_P(EveryPattern, PixelsAtOnceGetThePointsTheyGetAlone) {
  std::vector<std::uint64_t> keys;
  for (int lane = 0; lane < 16; ++lane) keys.push_back(pixel_key(5, 3, 40 + lane % 4, lane / 4));
  for (std::size_t n : {1u, 7u, 16u, 27u}) {
    std::vector<SamplePoint> together(keys.size() * n);
    std::vector<std::size_t> placed(keys.size());
    pattern->generate_pixels(keys, together, placed);
    for (std::size_t p = 0; p < keys.size(); ++p) {
      std::vector<SamplePoint> alone(n);
      ASSERT_EQ(placed[p], pattern->generate(keys[p], alone)) << "n " << n << " pixel " << p;
      EXPECT_TRUE(std::equal(alone.begin(), alone.end(), together.begin() + p * n))
          << "n " << n << " pixel " << p;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Patterns, EveryPattern, ::testing::ValuesIn(every_variant()),
                         variant_name);

template <class Predicate>
std::vector<Variant> variants_where(Predicate keep) {
  std::vector<Variant> v;
  for (const Variant& variant : every_variant()) {
    if (keep(variant)) v.push_back(variant);
  }
  return v;
}

std::vector<Variant> progressive_variants() {
  return variants_where([](const Variant& variant) {
    return make_pattern({.name = variant.name,
                         .dims = variant.dims,
                         .space_time = variant.padded ? SpaceTime::Padded : SpaceTime::Cube})
        ->traits()
        .progressive;
  });
}

class ProgressivePattern : public EveryPattern {};

TEST_P(ProgressivePattern, ExtendsItsPrefixes) {
  ASSERT_TRUE(pattern->traits().progressive);
  const auto shorter = points_of(*pattern, 100, pixel_key(2, 3, 4, 5));
  const auto longer = points_of(*pattern, 300, pixel_key(2, 3, 4, 5));
  for (std::size_t i = 0; i < shorter.size(); ++i) EXPECT_EQ(shorter[i], longer[i]) << i;
}

INSTANTIATE_TEST_SUITE_P(Patterns, ProgressivePattern, ::testing::ValuesIn(progressive_variants()),
                         variant_name);

// A pixel's estimate is the mean over its points, so it is unbiased when the points, pooled,
// are uniform over the cube: jointly, not only axis by axis. Pooled over 131,072 pixels of 16
// points, the counts in a 16x16 grid of (x, y) (16x16x16 of (x, y, t) in 3D) must pass a
// chi-square bound (multi-jittered without its fine rotations fails it: 648 against 390). The
// regular lattice and semi-jitter's shrunken strata are not uniform by design, so they are
// left out.
std::vector<Variant> uniform_variants() {
  return variants_where([](const Variant& variant) {
    return variant.name != "regular" && variant.name != "semi-jittered";
  });
}

class UniformPattern : public EveryPattern {};

TEST_P(UniformPattern, PointsPooledOverPixelsAreUniformOverTheCube) {
  const std::size_t n = 16, pixels = 131072, side = 16;
  const std::size_t bins = GetParam().dims == 3 ? side * side * side : side * side;
  std::vector<double> counts(bins, 0.0);
  std::vector<SamplePoint> out(n);
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    ASSERT_EQ(pattern->generate(
                  pixel_key(3, 1, static_cast<int>(pixel % 64), static_cast<int>(pixel / 64)), out),
              n);
    for (const SamplePoint& p : out) {
      const auto bin = [&](double v) { return static_cast<std::size_t>(v * side); };
      counts[(bin(p.t) * side + bin(p.y)) * side + bin(p.x)] += 1;
    }
  }
  EXPECT_TRUE(testing::chi_square_passes(
      counts, static_cast<double>(n * pixels) / static_cast<double>(bins)));
}

INSTANTIATE_TEST_SUITE_P(Patterns, UniformPattern, ::testing::ValuesIn(uniform_variants()),
                         variant_name);

TEST(PatternTraits, SayWhatEachPatternCanDo) {
  auto traits = [](const std::string& name, bool padded = false) {
    return make_pattern({.name = name, .space_time = padded ? SpaceTime::Padded : SpaceTime::Cube})
        ->traits();
  };
  for (const char* name : {"random", "best-candidate", "halton", "sobol"}) {
    EXPECT_TRUE(traits(name).progressive) << name;
  }
  for (const char* name : {"hammersley", "n-rooks", "larcher-pillichshammer", "jittered"}) {
    EXPECT_TRUE(traits(name).needs_count) << name;
    EXPECT_FALSE(traits(name).progressive) << name;
  }
  EXPECT_TRUE(traits("poisson-disk").can_fail);
  EXPECT_FALSE(traits("halton", true).progressive);  // padding stratifies time over n
}

TEST(Strata, FactorsCloseToACube) {
  auto s = balanced_strata(64, 3);
  EXPECT_EQ(s.nx * 100 + s.ny * 10 + s.nt, 444u);
  s = balanced_strata(16, 3);
  EXPECT_EQ(s.nx * 100 + s.ny * 10 + s.nt, 224u);
  s = balanced_strata(16, 2);
  EXPECT_EQ(s.nx * 10 + s.ny, 44u);
  s = balanced_strata(8, 2);
  EXPECT_EQ(s.nx * 10 + s.ny, 42u);
  EXPECT_EQ(balanced_strata(60, 3).count(), 60u);
  EXPECT_EQ(balanced_strata(1, 3).count(), 1u);
}

std::size_t distinct_cells(const std::vector<SamplePoint>& points, const Strata& s) {
  std::set<std::size_t> cells;
  for (const SamplePoint& p : points) {
    const auto ix = static_cast<std::size_t>(p.x * s.nx);
    const auto iy = static_cast<std::size_t>(p.y * s.ny);
    const auto it = static_cast<std::size_t>(p.t * s.nt);
    cells.insert((it * s.ny + iy) * s.nx + ix);
  }
  return cells.size();
}

// Each axis cut into n slabs holds one point per slab.
void expect_latin(const std::vector<SamplePoint>& points, int dims, const std::string& what) {
  const std::size_t n = points.size();
  for (int axis = 0; axis < dims; ++axis) {
    std::set<std::size_t> slabs;
    for (const SamplePoint& p : points) {
      const double v = axis == 0 ? p.x : axis == 1 ? p.y : p.t;
      slabs.insert(static_cast<std::size_t>(v * n));
    }
    EXPECT_EQ(slabs.size(), n) << what << " axis " << axis;
  }
}

TEST(Jittered, OnePointPerStratum) {
  for (int dims : {2, 3}) {
    const auto pattern = make_pattern({.name = "jittered", .dims = dims});
    for (std::size_t n : {16u, 27u, 64u, 60u}) {
      EXPECT_EQ(
          distinct_cells(points_of(*pattern, n, pixel_key(3, 0, 0, 0)), balanced_strata(n, dims)),
          n)
          << "dims " << dims << " n " << n;
    }
  }
}

TEST(SemiJittered, StaysInsideTheShrunkenStrata) {
  const auto pattern = make_pattern({.name = "semi-jittered", .dims = 3, .jitter_extent = 0.5});
  const std::size_t n = 64;  // 4 x 4 x 4
  for (const SamplePoint& p : points_of(*pattern, n, pixel_key(1, 0, 0, 0))) {
    for (double v : {p.x, p.y, p.t}) {
      const double within = v * 4 - std::floor(v * 4);  // position inside its stratum
      EXPECT_GE(within, 0.25 - 1e-12);
      EXPECT_LE(within, 0.75 + 1e-12);
    }
  }
}

TEST(NRooks, OnePointPerSlabInEveryAxis) {
  for (int dims : {2, 3}) {
    const auto pattern = make_pattern({.name = "n-rooks", .dims = dims});
    for (std::size_t n : {5u, 16u, 100u}) {
      expect_latin(points_of(*pattern, n, pixel_key(4, 0, 1, 1)), dims,
                   "n-rooks " + std::to_string(n));
    }
  }
}

TEST(MultiJittered, IsJitteredAndNRooksAtOnce) {
  for (int dims : {2, 3}) {
    const auto pattern = make_pattern({.name = "multi-jittered", .dims = dims});
    for (std::size_t n : {16u, 24u, 64u}) {
      const auto points = points_of(*pattern, n, pixel_key(5, 0, 2, 2));
      expect_latin(points, dims, "multi-jittered " + std::to_string(n));
      Strata cells = balanced_strata(n, 2);
      EXPECT_EQ(distinct_cells(points, cells), n);
    }
  }
}

TEST(Regular, IsExactlyTheLattice) {
  const auto pattern = make_pattern({.name = "regular", .dims = 3});
  const auto points = points_of(*pattern, 64, pixel_key(9, 9, 9, 9));
  std::set<std::tuple<double, double, double>> expected, got;
  for (int t = 0; t < 4; ++t) {
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x) expected.insert({(x + 0.5) / 4, (y + 0.5) / 4, (t + 0.5) / 4});
    }
  }
  for (const SamplePoint& p : points) got.insert({p.x, p.y, p.t});
  EXPECT_EQ(got, expected);
}

// Random points are not stratified: over many pixels some stratum of a 4x4 grid is empty.
TEST(Random, IsNotStratified) {
  const auto pattern = make_pattern({.name = "random", .dims = 2});
  int unstratified = 0;
  for (int pixel = 0; pixel < 20; ++pixel) {
    unstratified += distinct_cells(points_of(*pattern, 16, pixel_key(0, 0, pixel, 0)),
                                   balanced_strata(16, 2)) < 16;
  }
  EXPECT_GE(unstratified, 19);
}

TEST(Padded, TimeIsOneShuffledStratumPerPoint) {
  const auto pattern = make_pattern({.name = "hammersley", .space_time = SpaceTime::Padded});
  for (std::size_t n : {16u, 50u}) {
    const auto points = points_of(*pattern, n, pixel_key(6, 0, 3, 3));
    std::set<std::size_t> slabs;
    for (const SamplePoint& p : points) slabs.insert(static_cast<std::size_t>(p.t * n));
    EXPECT_EQ(slabs.size(), n);
    // Shuffled: time does not simply follow the point order.
    std::size_t in_order = 0;
    for (std::size_t i = 0; i < n; ++i) in_order += static_cast<std::size_t>(points[i].t * n) == i;
    EXPECT_LT(in_order, n / 2);
  }
}

TEST(PatternFactory, UnknownNamesAndBadParametersAreInputErrors) {
  try {
    make_pattern({.name = "bogus"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larcher-pillichshammer"), std::string::npos);
  }
  EXPECT_THROW(make_pattern({.name = "semi-jittered", .jitter_extent = 1.5}), InputError);
  EXPECT_THROW(make_pattern({.name = "poisson-disk", .poisson_radius = 0}), InputError);
  EXPECT_THROW(make_pattern({.name = "best-candidate", .best_candidate_quality = 0}), InputError);
  EXPECT_THROW(make_pattern({.name = "halton", .dims = 2, .space_time = SpaceTime::Padded}),
               InputError);
}

}  // namespace
}  // namespace shutter
