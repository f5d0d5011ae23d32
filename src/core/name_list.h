#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shutter {

// "a, b, c": the valid choices of an option, for help text and error messages.
inline std::string join(const std::vector<std::string>& names, std::string_view separator = ", ") {
  std::string out;
  for (const std::string& name : names) {
    if (!out.empty()) out += separator;
    out += name;
  }
  return out;
}

}  // namespace shutter
