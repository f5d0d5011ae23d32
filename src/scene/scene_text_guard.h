#pragma once

#include <string>
#include <string_view>

namespace shutter {

// Refuses, naming the line and column, the scene texts that toml++ 3.3 (Debian 12) cannot be
// trusted with, before it sees them:
// - a non-ASCII byte anywhere but in a comment. Scene files need none (their only strings are
//   keywords), and toml++ reaches undefined behaviour on some non-ASCII code points outside
//   comments (its issues #190 and #295, found again by our fuzzer);
// - a dotted key of more than max_key_depth parts. Scene keys have at most three, and toml++
//   recurses once per part, so tens of thousands overflow the stack.
void check_scene_text(std::string_view text, const std::string& source_name);

inline constexpr int max_key_depth = 32;

}  // namespace shutter
