#include "io/video_reader.h"

#include "io/video_library.h"

namespace shutter {

std::unique_ptr<VideoReader> open_video(const std::string& path) {
  return video_library().open_reader(path);
}

}  // namespace shutter
