#include "io/video_library.h"

#include <stdexcept>

#include "io/plugin_library.h"

namespace shutter {

namespace {

const VideoLibrary& load_video_library() {
  using Entry = const VideoLibrary* (*)();
  const auto entry = reinterpret_cast<Entry>(
      plugin_entry("libshutter_libav.so", SHUTTER_LIBAV_PLUGIN, video_library_symbol));
  const VideoLibrary* library = entry();
  if (!library || library->version != video_library_version) {
    throw std::runtime_error("libshutter_libav.so is not this build's video plug-in");
  }
  return *library;
}

}  // namespace

const VideoLibrary& video_library() {
  static const VideoLibrary& library = load_video_library();
  return library;
}

}  // namespace shutter
