#include "anim/frame_range.h"

#include <charconv>

#include "core/error.h"

namespace shutter {

namespace {

std::int64_t parse_number(const std::string& text, const std::string& whole) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) {
    throw InputError("--frames " + whole + ": expected A-B or A with whole frame numbers");
  }
  return value;
}

}  // namespace

FrameRange parse_frame_range(const std::string& text, std::int64_t frame_count,
                             const std::string& holder) {
  if (text.empty()) return {0, frame_count - 1};
  const auto dash = text.find('-');
  FrameRange r;
  if (dash == std::string::npos) {
    r.first = r.last = parse_number(text, text);
  } else {
    r.first = parse_number(text.substr(0, dash), text);
    r.last = parse_number(text.substr(dash + 1), text);
  }
  if (r.first > r.last) throw InputError("--frames " + text + ": the range is empty");
  if (r.first < 0 || r.last >= frame_count) {
    throw InputError("--frames " + text + ": " + holder + " has frames 0-" +
                     std::to_string(frame_count - 1));
  }
  return r;
}

}  // namespace shutter
