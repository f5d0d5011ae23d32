#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace shutter {

// The H.264 encoder's options, shared by every command that writes video.
struct VideoOptions {
  int crf = 18;
  // x264's speed against compression. A render shares the cores with the encoder, and
  // "veryfast" (no trellis, one reference frame) spends about 12 ms of CPU less per 640x360
  // frame than "medium", x264's own default, roughly a third of its cost, for 0.3-1 dB of
  // PSNR at CRF 18 on the wagon wheel and files of about the same size.
  std::string preset = "veryfast";
};

void add_video_options(CLI::App& command, VideoOptions& options);

}  // namespace shutter
