#pragma once

#include "io/frame_pattern.h"
#include "io/frame_sink.h"

namespace shutter {

// One image file per frame, named by the frame's own number (so frames rendered in separate
// runs land side by side), with its passes when it has any (a multi-layer EXR). Each file
// appears complete or not at all.
class ImageSequenceSink final : public FrameSink {
 public:
  explicit ImageSequenceSink(FramePattern pattern) : pattern_(std::move(pattern)) {}
  void write(std::int64_t frame, const Image& image) override;
  void take_frame(std::int64_t frame, RenderedFrame rendered) override;
  void finish() override {}

 private:
  FramePattern pattern_;
};

}  // namespace shutter
