#pragma once

#include <string>

namespace shutter {

enum class VideoCodec {
  H264,  // .mp4: libx264, yuv420p (BT.709, limited range), quality set by CRF
  Ffv1,  // .mkv: lossless 8-bit RGB, so frames decode to exactly what was written
};

struct VideoSettings {
  int width = 0;
  int height = 0;
  double fps = 24;
  int crf = 18;  // H.264 constant rate factor: 0 best, 51 worst
  // x264's speed against compression. A render shares the cores with the encoder, and
  // "ultrafast" costs far less CPU a frame than "veryfast" and keeps closer to the frames (no
  // adaptive quantisation trades fidelity for perceived detail), for larger files: the
  // figures are in docs/performance.md.
  std::string preset = "ultrafast";
};

}  // namespace shutter
