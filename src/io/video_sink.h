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
  // x264's speed against compression. A render shares the cores with the encoder, and at CRF
  // 18 "ultrafast" costs 2.2-2.5 ms of CPU per distinct 640x360 wheel frame where "veryfast"
  // costs 5.8-6.1, and keeps closer to the frames (43.1 dB against 39.4, and less added
  // flicker: no adaptive quantisation trades fidelity for perceived detail); its files are
  // about 1.7 times larger.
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
