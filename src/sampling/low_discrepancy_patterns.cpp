#include "sampling/low_discrepancy_patterns.h"

#include <array>

#include "core/hash.h"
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

// Burley's hash-based Owen scrambling: a Laine–Karras permutation of the bit-reversed value
// (so each bit is flipped depending only on the bits above it), reversed back. Takes the
// reversed value, which the raw set stores, to save a reversal per coordinate.
constexpr std::uint32_t owen_scramble_reversed(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverse_bits(x);
}

// A coordinate made of 32 fraction bits is exact in a double, and so is the way back.
std::uint32_t bits_of(double v) {
  return static_cast<std::uint32_t>(v * 0x1.0p32);
}

// The raw set with every coordinate's 32 bits reversed, for Owen scrambling.
PrecomputedSets::Set reversed(const PrecomputedSets::Set& raw) {
  PrecomputedSets::Set out(raw.size());
  auto flip = [](double v) { return unit_from_bits(reverse_bits(bits_of(v))); };
  for (std::size_t i = 0; i < raw.size(); ++i)
    out[i] = {flip(raw[i].x), flip(raw[i].y), flip(raw[i].t)};
  return out;
}

std::unique_ptr<Pattern> make(std::string name, int dims, PatternTraits traits,
                              ConstructedPattern::Construction construction,
                              ConstructedPattern::Scrambling scrambling, Randomization r) {
  return std::make_unique<ConstructedPattern>(std::move(name), dims, traits,
                                              std::move(construction), scrambling, r);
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
                                       Construction construction, Scrambling scrambling,
                                       Randomization randomization)
    : BasicPattern(std::move(name), dims, traits),
      scrambling_(scrambling),
      randomization_(randomization),
      raw_(1,
           [construction](std::size_t n, std::uint64_t) {
             PrecomputedSets::Set set(n);
             construction(set);
             return set;
           }),
      reversed_(1, [construction](std::size_t n, std::uint64_t) {
        PrecomputedSets::Set set(n);
        construction(set);
        return reversed(set);
      }) {}

std::size_t ConstructedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const bool randomized = randomization_ != Randomization::None;
  if (scrambling_ == Scrambling::ToroidalShift || !randomized) {
    return place_precomputed(raw_.get(out.size()), key, dims_, randomized, out);
  }
  const auto& raw = reversed_.get(out.size()).front();
  std::uint32_t seeds[3];
  for (int d = 0; d < 3; ++d) seeds[d] = static_cast<std::uint32_t>(hash_combine(key, d + 1));
  auto scramble = [](double v, std::uint32_t seed) {
    return unit_from_bits(owen_scramble_reversed(bits_of(v), seed));
  };
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].x = scramble(raw[i].x, seeds[0]);
    out[i].y = scramble(raw[i].y, seeds[1]);
    out[i].t = dims_ == 3 ? scramble(raw[i].t, seeds[2]) : 0.0;
  }
  return out.size();
}

std::unique_ptr<Pattern> make_hammersley(int dims, Randomization r) {
  return make(
      "hammersley", dims, {.needs_count = true},
      [dims](std::span<SamplePoint> out) {
        const double n = static_cast<double>(out.size());
        for (std::size_t i = 0; i < out.size(); ++i) {
          out[i] = {i / n, radical_inverse(2, i), dims == 3 ? radical_inverse(3, i) : 0.0};
        }
      },
      ConstructedPattern::Scrambling::ToroidalShift, r);
}

std::unique_ptr<Pattern> make_halton(int dims, Randomization r) {
  return make(
      "halton", dims, {.progressive = true},
      [dims](std::span<SamplePoint> out) {
        for (std::size_t i = 0; i < out.size(); ++i) {
          out[i] = {radical_inverse(2, i), radical_inverse(3, i),
                    dims == 3 ? radical_inverse(5, i) : 0.0};
        }
      },
      ConstructedPattern::Scrambling::ToroidalShift, r);
}

std::unique_ptr<Pattern> make_larcher_pillichshammer(int dims, Randomization r) {
  return make(
      "larcher-pillichshammer", dims, {.needs_count = true},
      [dims](std::span<SamplePoint> out) {
        const double n = static_cast<double>(out.size());
        for (std::size_t i = 0; i < out.size(); ++i) {
          const auto lp = larcher_pillichshammer_bits(static_cast<std::uint32_t>(i));
          out[i] = {i / n, unit_from_bits(lp), dims == 3 ? radical_inverse(3, i) : 0.0};
        }
      },
      ConstructedPattern::Scrambling::ToroidalShift, r);
}

std::unique_ptr<Pattern> make_sobol(int dims, Randomization r) {
  return make(
      "sobol", dims, {.progressive = true},
      [dims](std::span<SamplePoint> out) {
        for (std::size_t i = 0; i < out.size(); ++i) {
          const auto index = static_cast<std::uint32_t>(i);
          out[i] = {unit_from_bits(sobol_bits(index, 0)), unit_from_bits(sobol_bits(index, 1)),
                    dims == 3 ? unit_from_bits(sobol_bits(index, 2)) : 0.0};
        }
      },
      ConstructedPattern::Scrambling::Owen, r);
}

}  // namespace shutter
