#pragma once

#include <functional>

#include "anim/frame_range.h"
#include "io/frame_sink.h"
#include "render/frame_integrator.h"

namespace shutter {

struct FrameRecord {
  std::int64_t frame = 0;
  std::int64_t index = 0;  // position within the range, from 0
  FrameStats render;
  double write_seconds = 0;
};

// Renders a range of frames in order and streams each to the sink as soon as it is done, so
// memory holds one frame whatever the length of the sequence. The observer hears of every
// frame after it is written (progress lines, statistics).
void render_sequence(const FrameIntegrator& renderer, const FrameRange& range, FrameSink& sink,
                     const std::function<void(const FrameRecord&)>& observer);

}  // namespace shutter
