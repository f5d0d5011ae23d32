// The video plug-in's one exported symbol: its table (io/video_library.h).
#include "libav_plugin/libav_video.h"

extern "C" __attribute__((visibility("default"))) const shutter::VideoLibrary*
shutter_video_library() {
  static const shutter::VideoLibrary library{.version = shutter::video_library_version,
                                             .open_encoder = shutter::open_libav_encoder,
                                             .open_reader = shutter::open_libav_reader};
  return &library;
}
