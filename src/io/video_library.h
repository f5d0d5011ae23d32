#pragma once

#include <memory>
#include <string>

#include "core/rgb8_image.h"
#include "io/video_reader.h"
#include "io/video_settings.h"

namespace shutter {

// An encoder the video plug-in opened: 8-bit sRGB frames in, in order, and a file out.
class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  virtual void encode(const Rgb8Image& frame) = 0;
  // Flushes the encoder and writes the trailer: the file is then whole.
  virtual void finish() = 0;
};

// What shutter asks of FFmpeg's libavcodec, libavformat and libswscale, as a table of
// functions in a plug-in of their own (libav_plugin/, libshutter_libav.so). The codecs bring
// well over a hundred shared libraries (x264, dav1d, TLS and the rest) whose loading cost every
// process more than a small render; behind the plug-in only the processes that write or read
// a video load them, when they first do. Errors in the user's files or options are
// InputErrors naming the file.
struct VideoLibrary {
  int version;  // video_library_version: the plug-in and the program are from one build
  // Writes the video to `path`, a temporary name; messages name `shown_as`, its final path,
  // whose extension picks the container.
  std::unique_ptr<VideoEncoder> (*open_encoder)(const std::string& path,
                                                const std::string& shown_as, VideoCodec codec,
                                                const VideoSettings& settings);
  std::unique_ptr<VideoReader> (*open_reader)(const std::string& path);
};

inline constexpr int video_library_version = 1;
// The symbol the plug-in exports: a function returning its table.
inline constexpr const char* video_library_symbol = "shutter_video_library";

// The plug-in's table, loaded on first use (thread-safe; io/plugin_library.h says where from).
const VideoLibrary& video_library();

}  // namespace shutter
