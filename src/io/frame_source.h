#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/image.h"

namespace shutter {

// Frames read back in order from a video or an image sequence, as linear RGB, so that every
// tool that reads frames (encode, montage, compare, analyse) takes either kind of input.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::optional<Image> next() = 0;
  // Frames per second where the input says (videos); 0 for image sequences.
  virtual double fps() const = 0;
};

// A path with %d (frame_%04d.png) is a sequence: it must have no missing or duplicated frame
// numbers between its first and last file, or the error lists them. With `expected`, it must
// hold exactly those frames (files outside the range are left out), so that assembling shards
// rendered apart notices a shard that is missing at either end. An image file (.exr, .png,
// ...) is a one-frame sequence. Anything else is decoded as a video.
struct ExpectedFrames {
  std::int64_t first = 0, last = 0;
};
std::unique_ptr<FrameSource> open_frames(const std::string& path,
                                         std::optional<ExpectedFrames> expected = std::nullopt);

}  // namespace shutter
