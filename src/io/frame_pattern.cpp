#include "io/frame_pattern.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "core/error.h"

namespace shutter {

namespace {

// Where a frame number %d or %0Nd starts at or after `from`, and the index just past its 'd';
// npos when there is none. Any other '%' is part of the name ("100%.mp4").
std::pair<std::size_t, std::size_t> find_frame_number(const std::string& path, std::size_t from) {
  for (auto percent = path.find('%', from); percent != std::string::npos;
       percent = path.find('%', percent + 1)) {
    std::size_t i = percent + 1;
    while (i < path.size() && std::isdigit(static_cast<unsigned char>(path[i]))) ++i;
    if (i < path.size() && path[i] == 'd') return {percent, i + 1};
  }
  return {std::string::npos, std::string::npos};
}

}  // namespace

std::optional<FramePattern> FramePattern::parse(const std::string& path) {
  const auto [percent, end] = find_frame_number(path, 0);
  if (percent == std::string::npos) return std::nullopt;
  int width = 0;
  for (std::size_t i = percent + 1; i + 1 < end; ++i) {
    width = width * 10 + (path[i] - '0');
    if (width > 32) throw InputError(path + ": frame number width over 32 digits");
  }
  FramePattern p;
  p.text_ = path;
  p.width_ = width;
  const std::filesystem::path full(path.substr(0, percent));
  p.directory_ = full.has_parent_path() ? full.parent_path().string() : ".";
  p.prefix_ = path.substr(0, percent);
  p.suffix_ = path.substr(end);
  if (find_frame_number(path, end).first != std::string::npos ||
      p.suffix_.find('/') != std::string::npos) {
    throw InputError(path + ": the frame number must be in the file name, once");
  }
  return p;
}

std::string FramePattern::path(std::int64_t frame) const {
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < width_) {
    number.insert(0, static_cast<std::size_t>(width_) - number.size(), '0');
  }
  return prefix_ + number + suffix_;
}

std::vector<FramePattern::Match> FramePattern::existing() const {
  std::vector<Match> found;
  const std::string name_prefix = std::filesystem::path(prefix_ + "x").filename().string();
  const std::string stem = name_prefix.substr(0, name_prefix.size() - 1);
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory_, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= stem.size() + suffix_.size()) continue;
    if (name.compare(0, stem.size(), stem) != 0) continue;
    if (name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0) continue;
    const std::string digits = name.substr(stem.size(), name.size() - stem.size() - suffix_.size());
    if (digits.size() > 18 || static_cast<int>(digits.size()) < width_) continue;
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(c); })) {
      continue;
    }
    found.push_back({std::stoll(digits), entry.path().string()});
  }
  std::sort(found.begin(), found.end(), [](const Match& a, const Match& b) {
    return a.frame != b.frame ? a.frame < b.frame : a.path < b.path;
  });
  return found;
}

}  // namespace shutter
