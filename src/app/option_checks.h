#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>

namespace shutter {

// Option checks that say what kind of value was expected. CLI11's Range says "Value 16.5 not
// in range 1 to 1048576" of a fraction given to a whole-number option, and its integer
// conversion wraps "-1" and saturates "18446744073709551616" into a valid seed.

// A whole number from min to max, given as plain digits (a sign for a signed type).
template <class Integer>
CLI::Validator whole_number(Integer min, Integer max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        Integer value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end || value < min || value > max) {
          return "expected a whole number from " + std::to_string(min) + " to " +
                 std::to_string(max) + ", not " + text;
        }
        return "";
      },
      "INT in [" + std::to_string(min) + " - " + std::to_string(max) + "]");
}

// A 64-bit unsigned value: a seed. Its help keeps CLI11's type name alone (UINT).
inline CLI::Validator whole_number_64() {
  return whole_number<std::uint64_t>(0, std::numeric_limits<std::uint64_t>::max()).description("");
}

// A finite number from min to max.
inline CLI::Validator number_in(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        double value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end ||
            !(value >= min && value <= max)) {
          return "expected a number from " + CLI::detail::to_string(min) + " to " +
                 CLI::detail::to_string(max) + ", not " + text;
        }
        return "";
      },
      "FLOAT in [" + CLI::detail::to_string(min) + " - " + CLI::detail::to_string(max) + "]");
}

}  // namespace shutter
