#include "io/image_sequence_sink.h"

#include "io/image_file.h"

namespace shutter {

void ImageSequenceSink::write(std::int64_t frame, const Image& image) {
  write_image(pattern_.path(frame), image);
}

}  // namespace shutter
