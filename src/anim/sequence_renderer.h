#pragma once

#include <functional>
#include <vector>

#include "anim/frame_range.h"
#include "io/frame_sink.h"
#include "render/frame_integrator.h"

namespace shutter {

struct FrameRecord {
  std::int64_t frame = 0;
  std::int64_t index = 0;  // position among the frames being rendered, from 0
  FrameStats render;
  double write_seconds = 0;
};

struct SequenceResult {
  std::int64_t frames_written = 0;
  bool stopped = false;  // a stop was requested: the sink was not finished
};

// Renders frames in order and streams each to the sink as soon as it is done, so memory holds
// one frame whatever the length of the sequence. The observer hears of every frame after it is
// written (progress lines, statistics). At a stop request (core/stop_request.h) it abandons
// the frame in progress and leaves the sink unfinished, which for a video means removed, while
// every image already written stays complete.
SequenceResult render_sequence(const FrameIntegrator& renderer,
                               const std::vector<std::int64_t>& frames, FrameSink& sink,
                               const std::function<void(const FrameRecord&)>& observer);

}  // namespace shutter
