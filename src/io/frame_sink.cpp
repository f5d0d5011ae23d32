#include "io/frame_sink.h"

#include <stdexcept>

namespace shutter {

void FrameSink::take_frame(std::int64_t frame, RenderedFrame rendered) {
  if (!rendered.passes.empty()) throw std::logic_error("this output does not store passes");
  take(frame, std::move(rendered.beauty));
}

}  // namespace shutter
