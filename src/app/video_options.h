#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "io/video_sink.h"

namespace shutter {

// The H.264 encoder's options, shared by every command that writes video; their defaults are
// the encoder's own (io/video_sink.h).
struct VideoOptions {
  int crf = VideoSettings{}.crf;
  std::string preset = VideoSettings{}.preset;
};

void add_video_options(CLI::App& command, VideoOptions& options);

}  // namespace shutter
