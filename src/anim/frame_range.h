#pragma once

#include <cstdint>
#include <string>

namespace shutter {

// An inclusive range of frame numbers, as --frames A-B gives it.
struct FrameRange {
  std::int64_t first = 0;
  std::int64_t last = 0;
  std::int64_t count() const { return last - first + 1; }
};

// Parses "A-B" or "A" against a sequence of frame_count frames; an empty text means all of
// them. Throws InputError for anything malformed or outside the sequence, saying what holds
// the frames (`holder`: "the scene").
FrameRange parse_frame_range(const std::string& text, std::int64_t frame_count,
                             const std::string& holder = "the scene");

}  // namespace shutter
