#pragma once

#include <cstdint>

#include "core/image.h"
#include "core/rendered_frame.h"

namespace shutter {

// Where rendered frames go, one at a time and in order, so memory does not grow with the
// length of a sequence. finish() completes the output; a sink destroyed before finish()
// leaves nothing half-written behind.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void write(std::int64_t frame, const Image& image) = 0;
  // The same for a frame the caller no longer needs: a sink that keeps frames a while
  // (BackgroundSink) takes it without copying it.
  virtual void take(std::int64_t frame, Image image) { write(frame, image); }
  // A frame with its passes. Only sinks that store passes (image sequences of multi-layer
  // EXRs) take passes; the rest refuse a frame that has any, which the commands never give.
  virtual void take_frame(std::int64_t frame, RenderedFrame rendered);
  virtual void finish() = 0;
};

}  // namespace shutter
