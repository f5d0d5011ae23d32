#pragma once

#include "io/frame_pattern.h"
#include "io/frame_sink.h"

namespace shutter {

// One image file per frame, named by the frame's own number (so frames rendered in separate
// runs land side by side). Each file appears complete or not at all.
class ImageSequenceSink final : public FrameSink {
 public:
  explicit ImageSequenceSink(FramePattern pattern) : pattern_(std::move(pattern)) {}
  void write(std::int64_t frame, const Image& image) override;
  void finish() override {}

 private:
  FramePattern pattern_;
};

}  // namespace shutter
