#include "anim/sequence_renderer.h"

#include <chrono>

namespace shutter {

void render_sequence(const FrameIntegrator& renderer, const FrameRange& range, FrameSink& sink,
                     const std::function<void(const FrameRecord&)>& observer) {
  for (std::int64_t frame = range.first; frame <= range.last; ++frame) {
    FrameRecord record{.frame = frame, .index = frame - range.first};
    const Image image = renderer.render(frame, &record.render);
    const auto start = std::chrono::steady_clock::now();
    sink.write(frame, image);
    record.write_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (observer) observer(record);
  }
  sink.finish();
}

}  // namespace shutter
