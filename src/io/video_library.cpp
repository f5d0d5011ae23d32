#include "io/video_library.h"

#include "io/plugin_library.h"

namespace shutter {

const VideoLibrary& video_library() {
  static const VideoLibrary& library = plugin_table<VideoLibrary>(
      "libshutter_libav.so", SHUTTER_LIBAV_PLUGIN, video_library_symbol, video_library_version);
  return library;
}

}  // namespace shutter
