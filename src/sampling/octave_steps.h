#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace shutter {

// How close to a boundary, relative, a value must be for the logarithm to decide it: far
// beyond log2's error (a few units in its last place, even at the largest exponents) and the
// boundaries' own rounding.
inline constexpr double near_boundary = 1e-9;

// A scale of PerOctave equal steps an octave, on which the moving-bar model rounds a pixel's
// sizes and speed to its cells (sampling/model_verdicts.cpp). Every moving packet of a render
// asks for several values' steps, where a logarithm and its rounding cost more than the rest
// of the lookup: so the step comes from v's binary exponent and its mantissa's place among
// the boundaries between steps, and the logarithm is taken only within near_boundary of one.
// Only there could an exact tie, or log2's rounding, decide, so every step is the one
// lround(PerOctave·log2 v) gives. Inline, so that the boundaries' loop unrolls.
template <int PerOctave>
class OctaveSteps {
 public:
  static constexpr int per_octave = PerOctave;

  OctaveSteps() {
    for (int j = 0; j < PerOctave; ++j) boundaries_[j] = std::exp2((j + 0.5) / PerOctave);
  }

  // lround(PerOctave·log2 v), as an int.
  int exponent_of(double v) const {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    const auto biased = static_cast<int>(bits >> 52);  // with the sign: negatives fail below
    if (biased > 0 && biased < 0x7ff) {
      // v = mantissa·2^(biased - 1023), the mantissa in [1, 2).
      constexpr std::uint64_t fraction = (std::uint64_t{1} << 52) - 1;
      const double mantissa =
          std::bit_cast<double>((bits & fraction) | (std::uint64_t{1023} << 52));
      int passed = 0;
      bool clear = true;
      for (int j = 0; j < PerOctave; ++j) {
        passed += mantissa >= boundaries_[j];
        clear = clear && std::abs(mantissa - boundaries_[j]) > near_boundary * boundaries_[j];
      }
      if (clear) return PerOctave * (biased - 1023) + passed;
    }
    return static_cast<int>(std::lround(PerOctave * std::log2(v)));
  }
  double value_of(int exponent) const {
    return std::exp2(static_cast<double>(exponent) / PerOctave);
  }
  static constexpr double spread() { return 1.0 / PerOctave; }

 private:
  // 2^((j + 1/2)/PerOctave), in (1, 2): where PerOctave·log2 of a mantissa passes a half step.
  std::array<double, PerOctave> boundaries_{};
};

// Whether log2(x) >= Octaves: x against 2^Octaves, with the logarithm only within
// near_boundary of it.
template <int Octaves>
bool at_least_octaves(double x) {
  static_assert(Octaves > -64 && Octaves < 64);
  constexpr double power = [] {
    if constexpr (Octaves >= 0) {
      return static_cast<double>(std::uint64_t{1} << Octaves);
    } else {
      return 1.0 / static_cast<double>(std::uint64_t{1} << -Octaves);
    }
  }();
  if (x > power * (1 + near_boundary)) return true;
  if (x < power * (1 - near_boundary)) return false;
  return std::log2(x) >= Octaves;
}

}  // namespace shutter
