#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/srgb.h"

namespace shutter {
namespace {

// The sRGB curve's inverse in double precision, independent of the encoder's tables.
double decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

TEST(Srgb, EveryCodeDecodesAndEncodesBackToItself) {
  for (int c = 0; c < 256; ++c) {
    EXPECT_EQ(linear_to_srgb8(srgb8_to_linear(static_cast<std::uint8_t>(c))), c) << c;
  }
}

// Every float is rounded to the code nearest on the curve: code c covers linear values from
// decode((c - ½)/255) to decode((c + ½)/255). One float in 97 from 0 to just above 1, so that
// every bin of the encoder's table and every threshold is visited many times over.
TEST(Srgb, EncodingRoundsToTheNearestCodeOnTheCurve) {
  const auto last = std::bit_cast<std::uint32_t>(1.01f);
  int checked = 0;
  for (std::uint32_t bits = 0; bits <= last; bits += 97) {
    const float linear = std::bit_cast<float>(bits);
    const int code = linear_to_srgb8(linear);
    // Thresholds are kept as floats: allow their rounding, half a float ulp at 1.
    const double slack = 3e-8;
    if (code > 0) {
      ASSERT_GE(linear, decode((code - 0.5) / 255) - slack) << linear;
    }
    if (code < 255) {
      ASSERT_LT(linear, decode((code + 0.5) / 255) + slack) << linear;
    }
    ++checked;
  }
  EXPECT_GT(checked, 10'000'000);
}

TEST(Srgb, OutOfRangeValuesClamp) {
  EXPECT_EQ(linear_to_srgb8(-1.0f), 0);
  EXPECT_EQ(linear_to_srgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(linear_to_srgb8(1.0f), 255);
  EXPECT_EQ(linear_to_srgb8(1e30f), 255);
  EXPECT_EQ(linear_to_srgb8(std::numeric_limits<float>::infinity()), 255);
}

}  // namespace
}  // namespace shutter
