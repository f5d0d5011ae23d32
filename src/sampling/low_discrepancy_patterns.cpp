#include "sampling/low_discrepancy_patterns.h"

#include <array>

#include "core/hash.h"
#include "sampling/radical_inverse.h"

namespace shutter {

namespace {

void finish(Randomization r, std::uint64_t key, int dims, std::span<SamplePoint> out) {
  if (r == Randomization::ToroidalShift) toroidal_shift(key, dims, out);
}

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

// Burley's hash-based Owen scrambling: a Laine–Karras permutation on the bit-reversed value,
// so that each bit is flipped depending only on the bits above it.
constexpr std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
  x = reverse_bits(x);
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverse_bits(x);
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

std::size_t HammersleyPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const double n = static_cast<double>(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {i / n, radical_inverse(2, i), dims_ == 3 ? radical_inverse(3, i) : 0.0};
  }
  finish(randomization_, key, dims_, out);
  return out.size();
}

std::size_t HaltonPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {radical_inverse(2, i), radical_inverse(3, i),
              dims_ == 3 ? radical_inverse(5, i) : 0.0};
  }
  finish(randomization_, key, dims_, out);
  return out.size();
}

std::size_t LarcherPillichshammerPattern::generate(std::uint64_t key,
                                                   std::span<SamplePoint> out) const {
  const double n = static_cast<double>(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {i / n, unit_from_bits(larcher_pillichshammer_bits(static_cast<std::uint32_t>(i))),
              dims_ == 3 ? radical_inverse(3, i) : 0.0};
  }
  finish(randomization_, key, dims_, out);
  return out.size();
}

std::size_t SobolPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const bool scrambled = randomization_ != Randomization::None;
  std::array<std::uint32_t, 3> seeds{};
  for (int d = 0; d < 3; ++d) seeds[d] = static_cast<std::uint32_t>(hash_combine(key, d + 1));
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::array<double, 3> c{};
    for (int d = 0; d < dims_; ++d) {
      std::uint32_t bits = sobol_bits(static_cast<std::uint32_t>(i), d);
      if (scrambled) bits = owen_scramble(bits, seeds[d]);
      c[d] = unit_from_bits(bits);
    }
    out[i] = {c[0], c[1], c[2]};
  }
  return out.size();
}

}  // namespace shutter
