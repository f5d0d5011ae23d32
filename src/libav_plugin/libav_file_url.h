#pragma once

#include <string>

namespace shutter {

// The URL under which libav opens `path` as the plain file it names. Given a bare path, libav
// takes anything before a colon for a protocol ("file:x.mkv", "take:2.mkv") and would write
// elsewhere than the name shutter later renames; the explicit file protocol leaves the rest of
// the path as it is.
inline std::string libav_file_url(const std::string& path) {
  return "file:" + path;
}

}  // namespace shutter
