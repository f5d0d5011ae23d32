#pragma once

#include <memory>
#include <string>

#include "io/frame_sink.h"
#include "io/video_sink.h"

namespace shutter {

// The sink a path asks for: name_%04d.exr or .png is an image sequence, .mp4 an H.264 video,
// .mkv a lossless FFV1 video. Anything else is an InputError that lists these.
std::unique_ptr<FrameSink> make_sink(const std::string& path, const VideoSettings& video);

}  // namespace shutter
