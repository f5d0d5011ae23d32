#include "sampling/low_discrepancy_patterns.h"

#include <array>

#include "core/hash.h"
#include "core/split_mix64.h"
#include "sampling/owen_scramble.h"
#include "sampling/radical_inverse.h"

namespace shutter {

namespace {

using SobolMatrix = std::array<std::uint32_t, 32>;

// Direction numbers v_k (k = 1..32, stored from 0) from the primitive polynomial of degree s
// with coefficients a and initial m values, by the usual recurrence.
constexpr SobolMatrix sobol_matrix(int s, std::uint32_t a, std::array<std::uint32_t, 2> m) {
  SobolMatrix v{};
  for (int k = 0; k < s; ++k) v[k] = m[k] << (31 - k);
  for (int k = s; k < 32; ++k) {
    std::uint32_t value = v[k - s] ^ (v[k - s] >> s);
    for (int j = 1; j < s; ++j) {
      if ((a >> (s - 1 - j)) & 1u) value ^= v[k - j];
    }
    v[k] = value;
  }
  return v;
}

constexpr SobolMatrix dimension1 = sobol_matrix(1, 0, {1, 0});  // x + 1
constexpr SobolMatrix dimension2 = sobol_matrix(2, 1, {1, 3});  // x² + x + 1

// A coordinate made of 32 fraction bits is exact in a double, and so is the way back.
std::uint32_t bits_of(double v) {
  return static_cast<std::uint32_t>(v * 0x1.0p32);
}

std::unique_ptr<Pattern> make(std::string name, int dims, PatternTraits traits,
                              ConstructedPattern::Construction construction, Randomization r) {
  return std::make_unique<ConstructedPattern>(std::move(name), dims, traits,
                                              std::move(construction), r);
}

}  // namespace

std::uint32_t sobol_bits(std::uint32_t i, int dimension) {
  if (dimension == 0) return reverse_bits(i);
  const SobolMatrix& v = dimension == 1 ? dimension1 : dimension2;
  std::uint32_t x = 0;
  for (int k = 0; i; ++k, i >>= 1) {
    if (i & 1u) x ^= v[k];
  }
  return x;
}

ConstructedPattern::ConstructedPattern(std::string name, int dims, PatternTraits traits,
                                       Construction construction, Randomization randomization)
    : BasicPattern(std::move(name), dims, traits),
      randomization_(randomization),
      raw_(1,
           [construction](std::size_t n, std::uint64_t) {
             PrecomputedSets<SamplePoint>::Set set(n);
             construction(set);
             return set;
           }),
      scrambled_(16, [construction, dims](std::size_t n, std::uint64_t seed) {
        PrecomputedSets<SamplePoint>::Set raw(n);
        construction(raw);
        std::uint32_t seeds[3];
        for (int d = 0; d < 3; ++d) {
          seeds[d] = static_cast<std::uint32_t>(hash_combine(seed, d + 1));
        }
        PrecomputedSets<PointBits>::Set set(n);
        for (std::size_t i = 0; i < n; ++i) {
          set[i] = {owen_scramble(bits_of(raw[i].x), seeds[0]),
                    owen_scramble(bits_of(raw[i].y), seeds[1]),
                    dims == 3 ? owen_scramble(bits_of(raw[i].t), seeds[2]) : 0u};
        }
        return set;
      }) {}

std::size_t ConstructedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  if (randomization_ != Randomization::OwenScrambling) {
    return place_precomputed(raw_.get(out.size()), key, dims_,
                             randomization_ == Randomization::ToroidalShift, out);
  }
  const auto& pool = scrambled_.get(out.size());
  const auto& set = pool[mix64(key) % pool.size()];
  SplitMix64 rng(key, 0xd16);
  const std::uint64_t shift = rng.next_u64();
  const auto sx = static_cast<std::uint32_t>(shift), sy = static_cast<std::uint32_t>(shift >> 32);
  const std::uint32_t st = dims_ == 3 ? static_cast<std::uint32_t>(rng.next_u64()) : 0u;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {unit_from_bits(set[i].x ^ sx), unit_from_bits(set[i].y ^ sy),
              unit_from_bits(set[i].t ^ st)};
  }
  return out.size();
}

std::unique_ptr<Pattern> make_hammersley(int dims, bool randomized) {
  return make(
      "hammersley", dims, {.needs_count = true},
      [dims](std::span<SamplePoint> out) {
        const double n = static_cast<double>(out.size());
        for (std::size_t i = 0; i < out.size(); ++i) {
          out[i] = {i / n, radical_inverse(2, i), dims == 3 ? radical_inverse(3, i) : 0.0};
        }
      },
      randomized ? Randomization::ToroidalShift : Randomization::None);
}

std::unique_ptr<Pattern> make_halton(int dims, bool randomized) {
  return make(
      "halton", dims, {.progressive = true},
      [dims](std::span<SamplePoint> out) {
        for (std::size_t i = 0; i < out.size(); ++i) {
          out[i] = {radical_inverse(2, i), radical_inverse(3, i),
                    dims == 3 ? radical_inverse(5, i) : 0.0};
        }
      },
      randomized ? Randomization::ToroidalShift : Randomization::None);
}

std::unique_ptr<Pattern> make_larcher_pillichshammer(int dims, bool randomized) {
  return make(
      "larcher-pillichshammer", dims, {.needs_count = true},
      [dims](std::span<SamplePoint> out) {
        const double n = static_cast<double>(out.size());
        for (std::size_t i = 0; i < out.size(); ++i) {
          const auto lp = larcher_pillichshammer_bits(static_cast<std::uint32_t>(i));
          out[i] = {i / n, unit_from_bits(lp), dims == 3 ? radical_inverse(3, i) : 0.0};
        }
      },
      randomized ? Randomization::ToroidalShift : Randomization::None);
}

std::unique_ptr<Pattern> make_sobol(int dims, bool randomized) {
  return make(
      "sobol", dims, {.progressive = true},
      [dims](std::span<SamplePoint> out) {
        for (std::size_t i = 0; i < out.size(); ++i) {
          const auto index = static_cast<std::uint32_t>(i);
          out[i] = {unit_from_bits(sobol_bits(index, 0)), unit_from_bits(sobol_bits(index, 1)),
                    dims == 3 ? unit_from_bits(sobol_bits(index, 2)) : 0.0};
        }
      },
      randomized ? Randomization::OwenScrambling : Randomization::None);
}

}  // namespace shutter
