#include "render/corner_lattice.h"

#include "core/hash.h"
#include "sampling/owen_scramble.h"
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
  const double u = stratified_time(static_cast<std::uint64_t>(X / size),
                                   static_cast<std::uint64_t>(Y / size), 2 * level + kind);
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

namespace {

// The bits of v spread to the even positions: half of a Morton index.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0xffffffffULL;
  v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
  v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
  v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
  v = (v | (v << 2)) & 0x3333333333333333ULL;
  return (v | (v << 1)) & 0x5555555555555555ULL;
}

}  // namespace

double CornerLattice::stratified_time(std::uint64_t i, std::uint64_t j, int key_index) const {
  // Base-4 digit k of the Morton index is bits 2k and 2k+1, so its radical inverse in base 4
  // is its bits reversed, and a nested scrambling in base 2 is one in base 4. Its lowest 32
  // bits make the time; the rest, points 2^16 positions apart, choose the scrambling.
  const std::uint64_t morton = spread_bits(i) | (spread_bits(j) << 1);
  const auto seed = static_cast<std::uint32_t>(
      hash_combine(hash_combine(key_, static_cast<std::uint64_t>(key_index)), morton >> 32));
  const auto low = static_cast<std::uint32_t>(morton);
  return unit_from_bits(owen_scramble(reverse_bits(low), seed));
}

}  // namespace shutter
