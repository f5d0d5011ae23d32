#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/rgb8_image.h"

namespace shutter {

struct DecodedFrame {
  Rgb8Image image;
  double seconds = 0;  // presentation time
};

// Decodes the best video stream of a file with libavformat and libavcodec into 8-bit sRGB
// frames, one at a time. FFV1 RGB comes back exactly as written; YUV is converted with
// the BT.709 matrix the encoder tags.
class VideoReader {
 public:
  explicit VideoReader(const std::string& path);
  ~VideoReader();

  int width() const;
  int height() const;
  double fps() const;
  std::string codec_name() const;

  std::optional<DecodedFrame> next();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace shutter
