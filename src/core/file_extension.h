#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace shutter {

// A path's extension in lower case, ".mp4" for "wheel.MP4": file kinds are chosen by it, and
// a user's shift key should not decide them.
inline std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace shutter
