#include "io/image_sequence_sink.h"

#include "io/image_file.h"

namespace shutter {

void ImageSequenceSink::write(std::int64_t frame, const Image& image) {
  write_image(pattern_.path(frame), image);
}

void ImageSequenceSink::take_frame(std::int64_t frame, RenderedFrame rendered) {
  if (rendered.passes.empty()) {
    write(frame, rendered.beauty);
  } else {
    write_layered_image(pattern_.path(frame), rendered);
  }
}

}  // namespace shutter
