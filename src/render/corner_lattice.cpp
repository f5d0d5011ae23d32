#include "render/corner_lattice.h"

#include <cmath>

#include "core/hash.h"
#include "sampling/radical_inverse.h"

namespace shutter {

namespace {

double unit_interval(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

}  // namespace

CornerLattice::CornerLattice(const AdaptiveSettings& a, std::uint64_t seed, std::int64_t frame)
    : units_per_pixel_(2 << a.max_level),
      max_level_(a.max_level),
      initial_level_(a.min_level),
      jitter_(a.jitter_initial),
      key_(hash_combine(mix64(seed ^ 0x5bd1e9955bd1e995ULL), static_cast<std::uint64_t>(frame))) {}

FilmSample CornerLattice::at(long X, long Y) const {
  // The level at which the point is first sampled, as a square corner or a centre, and its
  // coordinates (i, j) in that level's square size.
  int level = 0, kind = 0;
  long size = units_per_pixel_;
  for (; level <= max_level_; ++level, size /= 2) {
    if (X % size == 0 && Y % size == 0) break;
    if (X % size == size / 2 && Y % size == size / 2) {
      kind = 1;
      break;
    }
  }
  const double u =
      stratified_time(static_cast<std::uint64_t>(X / size), static_cast<std::uint64_t>(Y / size),
                      hash_combine(key_, static_cast<std::uint64_t>(2 * level + kind)));
  double x = static_cast<double>(X), y = static_cast<double>(Y);
  if (jitter_ && level <= initial_level_) {
    // Within a quarter of the initial squares' size, so the jittered lattice keeps its order.
    const double reach = 0.5 * (units_per_pixel_ >> initial_level_);
    const std::uint64_t h = mix64(
        hash_combine(key_, (static_cast<std::uint64_t>(X) << 32) ^ static_cast<std::uint64_t>(Y)));
    x += (unit_interval(h) - 0.5) * reach;
    y += (unit_interval(mix64(h)) - 0.5) * reach;
  }
  return {.x = x / units_per_pixel_, .y = y / units_per_pixel_, .u = u};
}

double CornerLattice::instant(double first, std::uint32_t k) {
  const double t = first + radical_inverse(2, k);
  return t < 1 ? t : t - 1;
}

double CornerLattice::stratified_time(std::uint64_t i, std::uint64_t j, std::uint64_t key) {
  constexpr int digits = 10;
  static constexpr std::uint8_t permutations[24][4] = {
      {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {0, 3, 2, 1},
      {1, 0, 2, 3}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 0, 2}, {1, 3, 2, 0},
      {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 1, 0, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {2, 3, 1, 0},
      {3, 0, 1, 2}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 1, 2, 0}, {3, 2, 0, 1}, {3, 2, 1, 0}};
  std::uint64_t prefix = key, strata = 0;
  for (int k = 0; k < digits; ++k) {
    const unsigned digit = static_cast<unsigned>(((i >> k) & 1) | (((j >> k) & 1) << 1));
    const std::uint64_t h = mix64(prefix);
    const unsigned scrambled = permutations[h % 24][digit];
    strata = strata * 4 + scrambled;
    prefix = hash_combine(prefix, scrambled);
  }
  const double within = unit_interval(mix64(prefix));
  return (static_cast<double>(strata) + within) / static_cast<double>(1u << (2 * digits));
}

}  // namespace shutter
