#pragma once

#include <memory>
#include <string>

#include "io/frame_sink.h"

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

// Encodes frames with libavcodec and muxes them with libavformat under a temporary name; the
// file appears at its path only once finish() has written the trailer.
class VideoSink final : public FrameSink {
 public:
  VideoSink(const std::string& path, VideoCodec codec, const VideoSettings& settings);
  ~VideoSink() override;

  void write(std::int64_t frame, const Image& image) override;
  void finish() override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace shutter
