#pragma once

#include <string>

namespace shutter {

// Writes text (JSON statistics, CSV tables) atomically: all of it or nothing.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace shutter
