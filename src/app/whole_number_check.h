#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <string>

namespace shutter {

// An option check for a 64-bit unsigned value given as plain digits: CLI11 would wrap "-1" and
// saturate "18446744073709551616" into a valid seed without a word.
inline CLI::Validator whole_number_64() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end) {
          return "expected a whole number from 0 to 18446744073709551615, not " + text;
        }
        return "";
      },
      "");
}

}  // namespace shutter
