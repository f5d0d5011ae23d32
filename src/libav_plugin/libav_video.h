#pragma once

#include <memory>
#include <string>

#include "io/video_library.h"

namespace shutter {

// The two halves of the video plug-in's table (io/video_library.h).
std::unique_ptr<VideoEncoder> open_libav_encoder(const std::string& path,
                                                 const std::string& shown_as, VideoCodec codec,
                                                 const VideoSettings& settings);
std::unique_ptr<VideoReader> open_libav_reader(const std::string& path);

}  // namespace shutter
