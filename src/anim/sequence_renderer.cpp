#include "anim/sequence_renderer.h"

#include <chrono>
#include <optional>

#include "core/stop_request.h"

namespace shutter {

SequenceResult render_sequence(const FrameIntegrator& renderer,
                               const std::vector<std::int64_t>& frames, FrameSink& sink,
                               const std::function<void(const FrameRecord&)>& observer) {
  SequenceResult result;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    FrameRecord record{.frame = frames[i], .index = static_cast<std::int64_t>(i)};
    std::optional<RenderedFrame> rendered;
    try {
      abandon_frame_if_stop_requested();
      rendered = renderer.render_frame(frames[i], &record.render);
    } catch (const FrameAbandoned&) {
      result.stopped = true;
      return result;
    }
    const auto start = std::chrono::steady_clock::now();
    sink.take_frame(frames[i], std::move(*rendered));
    record.write_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++result.frames_written;
    if (observer) observer(record);
  }
  if (stop_requested()) {
    result.stopped = true;
    return result;
  }
  sink.finish();
  return result;
}

}  // namespace shutter
