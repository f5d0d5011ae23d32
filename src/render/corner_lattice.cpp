#include "render/corner_lattice.h"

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
      key_(hash_combine(mix64(seed ^ 0x5bd1e9955bd1e995ULL), static_cast<std::uint64_t>(frame))),
      scramble_table_(scramble_table()) {}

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

double CornerLattice::instant(double first, std::uint32_t k) {
  const double t = first + unit_from_bits(reverse_bits(k));
  return t < 1 ? t : t - 1;
}

namespace {

constexpr int scramble_digits = 10;
constexpr std::uint8_t digit_permutations[24][4] = {
    {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {0, 3, 2, 1},
    {1, 0, 2, 3}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 0, 2}, {1, 3, 2, 0},
    {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 1, 0, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {2, 3, 1, 0},
    {3, 0, 1, 2}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 1, 2, 0}, {3, 2, 0, 1}, {3, 2, 1, 0}};

// Digit k of the Morton index of (i, j).
unsigned morton_digit(std::uint64_t i, std::uint64_t j, int k) {
  return static_cast<unsigned>(((i >> k) & 1) | (((j >> k) & 1) << 1));
}

}  // namespace

unsigned CornerLattice::ScrambleState::permutation() const {
  return static_cast<unsigned>(mix64(prefix) % 24);
}

CornerLattice::ScrambleState CornerLattice::ScrambleState::after(unsigned permutation,
                                                                 unsigned digit) const {
  const unsigned scrambled = digit_permutations[permutation][digit];
  return {hash_combine(prefix, scrambled), strata * 4 + scrambled};
}

std::vector<CornerLattice::ScrambleState> CornerLattice::scramble_table() const {
  // Two keys a level (corners, centres), for the levels a point can be born at and the one
  // past them that at() gives a position that is neither.
  const int keys = 2 * (max_level_ + 2);
  std::vector<ScrambleState> table(static_cast<std::size_t>(keys) * table_size);
  for (int q = 0; q < keys; ++q) {
    ScrambleState* states = &table[static_cast<std::size_t>(q) * table_size];
    states[0] = {hash_combine(key_, static_cast<std::uint64_t>(q)), 0};
    // After d digits, state p holds digits 0..d-1 in its low 2d bits; digit d extends it, in
    // place: extending p writes p itself and states past the first 4^d.
    for (int d = 0, count = 1; d < table_digits; ++d, count *= 4) {
      for (int p = 0; p < count; ++p) {
        const ScrambleState from = states[p];
        const unsigned permutation = from.permutation();
        for (unsigned digit = 0; digit < 4; ++digit) {
          states[p + digit * count] = from.after(permutation, digit);
        }
      }
    }
  }
  return table;
}

double CornerLattice::stratified_time(std::uint64_t i, std::uint64_t j, int key_index) const {
  unsigned first_digits = 0;
  for (int k = 0; k < table_digits; ++k) first_digits |= morton_digit(i, j, k) << (2 * k);
  ScrambleState s =
      scramble_table_[static_cast<std::size_t>(key_index) * table_size + first_digits];
  for (int k = table_digits; k < scramble_digits; ++k) {
    s = s.after(s.permutation(), morton_digit(i, j, k));
  }
  const double within = unit_interval(mix64(s.prefix));
  return (static_cast<double>(s.strata) + within) /
         static_cast<double>(1u << (2 * scramble_digits));
}

}  // namespace shutter
