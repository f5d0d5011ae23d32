#include "anim/sequence_renderer.h"

#include <chrono>

namespace shutter {

SequenceResult render_sequence(const FrameIntegrator& renderer,
                               const std::vector<std::int64_t>& frames, FrameSink& sink,
                               const std::function<void(const FrameRecord&)>& observer,
                               const std::atomic<int>* stop) {
  SequenceResult result;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (stop && stop->load()) {
      result.stopped = true;
      return result;
    }
    FrameRecord record{.frame = frames[i], .index = static_cast<std::int64_t>(i)};
    Image image = renderer.render(frames[i], &record.render);
    const auto start = std::chrono::steady_clock::now();
    sink.take(frames[i], std::move(image));
    record.write_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++result.frames_written;
    if (observer) observer(record);
  }
  if (stop && stop->load()) {
    result.stopped = true;
    return result;
  }
  sink.finish();
  return result;
}

}  // namespace shutter
