#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shutter {

// A printf-style image-sequence path such as "out/frame_%04d.exr": one %d, optionally with a
// zero-padded width, standing for the frame number. Any other '%' is part of the name
// ("100%.mp4" is one file), so only a name holding %d or %0Nd is a pattern.
class FramePattern {
 public:
  // nullopt when the path holds no frame number (so it names a single file or a video).
  static std::optional<FramePattern> parse(const std::string& path);

  std::string path(std::int64_t frame) const;
  const std::string& text() const { return text_; }

  struct Match {
    std::int64_t frame;
    std::string path;
  };
  // The files on disk that match, ordered by frame number. Two files with one number
  // (frame_1.png and frame_01.png under "%d") both appear, so callers can report duplicates.
  std::vector<Match> existing() const;

 private:
  std::string text_, directory_, prefix_, suffix_;
  int width_ = 0;
};

}  // namespace shutter
