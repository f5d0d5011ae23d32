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

// The best video stream of a file, decoded one frame at a time into 8-bit sRGB by the video
// plug-in (io/video_library.h). FFV1 RGB comes back exactly as written; YUV is converted with
// the BT.709 matrix the encoder tags.
class VideoReader {
 public:
  virtual ~VideoReader() = default;

  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual double fps() const = 0;
  virtual std::string codec_name() const = 0;

  virtual std::optional<DecodedFrame> next() = 0;
};

// Throws InputError naming `path` when it is no video that can be read.
std::unique_ptr<VideoReader> open_video(const std::string& path);

}  // namespace shutter
