#pragma once

#include <memory>
#include <string>

#include "io/frame_sink.h"
#include "io/video_settings.h"

namespace shutter {

// Encodes frames into a video under a temporary name, through the video plug-in
// (io/video_library.h); the file appears at its path only once finish() has written the
// trailer.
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
