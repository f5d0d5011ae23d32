#pragma once

#include <string>
#include <string_view>

namespace shutter {

// Refuses a scene text with a non-ASCII byte anywhere but in a comment, naming its line and
// column. Scene files need none (their only strings are keywords), and toml++ 3.3 (Debian 12)
// reaches undefined behaviour on some non-ASCII code points outside comments (its issues #190
// and #295, found again by our fuzzer), so they must not get that far.
void check_scene_characters(std::string_view text, const std::string& source_name);

}  // namespace shutter
