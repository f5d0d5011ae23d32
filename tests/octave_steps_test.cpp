#include "sampling/octave_steps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/split_mix64.h"

namespace shutter {
namespace {

// The values a model cell rounds: spread over the exponents a pixel's sizes and speeds take
// and far beyond, each boundary between steps and its neighbouring doubles, exact ties, and
// the values the logarithm alone decides (0, subnormals, infinities, NaN, negatives).
std::vector<double> values_to_round(int per_octave) {
  std::vector<double> values = {0.0,
                                -0.0,
                                -1.0,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::min() / 3,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                1.0,
                                2.0,
                                0.25};
  SplitMix64 rng(per_octave);
  for (int k = 0; k < 200000; ++k) values.push_back(std::exp2(80 * rng.next_double() - 40));
  for (int e = -40 * per_octave; e <= 40 * per_octave; ++e) {
    double boundary = std::exp2((e + 0.5) / per_octave);
    for (int step = 0; step < 4; ++step) boundary = std::nextafter(boundary, 0.0);
    for (int step = 0; step < 9; ++step) {
      values.push_back(boundary);
      boundary = std::nextafter(boundary, 2 * boundary);
    }
  }
  return values;
}

template <int PerOctave>
void expect_the_logarithms_steps() {
  const OctaveSteps<PerOctave> steps;
  for (const double v : values_to_round(PerOctave)) {
    ASSERT_EQ(steps.exponent_of(v), static_cast<int>(std::lround(PerOctave * std::log2(v))))
        << "per octave " << PerOctave << " v " << v;
  }
}

TEST(OctaveSteps, EveryValueTakesTheStepOfItsRoundedLogarithm) {
  expect_the_logarithms_steps<2>();
  expect_the_logarithms_steps<8>();
}

// The powers of two and their neighbouring doubles too, where log2 rounds a value just below
// 2^k to k.
TEST(OctaveSteps, AtLeastOctavesIsTheLogarithmsComparison) {
  std::vector<double> values = values_to_round(1);
  for (double power : {0.25, 8.0}) {
    for (int step = 0; step < 4; ++step) power = std::nextafter(power, 0.0);
    for (int step = 0; step < 9; ++step, power = std::nextafter(power, 2 * power)) {
      values.push_back(power);
    }
  }
  for (const double v : values) {
    ASSERT_EQ(at_least_octaves<-2>(v), std::log2(v) >= -2) << v;
    ASSERT_EQ(at_least_octaves<3>(v), std::log2(v) >= 3) << v;
  }
}

}  // namespace
}  // namespace shutter
