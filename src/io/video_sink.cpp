#include "io/video_sink.h"

#include "core/error.h"
#include "core/srgb.h"
#include "io/pending_file.h"
#include "io/video_library.h"

namespace shutter {

// The pending file is the program's, not the plug-in's: its temporary name is in the table
// that the signal handler cleans up (io/pending_file.h).
struct VideoSink::State {
  PendingFile file;
  VideoSettings settings;
  std::unique_ptr<VideoEncoder> encoder;  // destroyed first: it closes the file
  bool finished = false;

  State(const std::string& path, const VideoSettings& s) : file(path), settings(s) {}
};

VideoSink::VideoSink(const std::string& path, VideoCodec codec, const VideoSettings& settings)
    : state_(std::make_unique<State>(path, settings)) {
  state_->encoder = video_library().open_encoder(state_->file.temp_path(), path, codec, settings);
}

VideoSink::~VideoSink() = default;

void VideoSink::write(std::int64_t frame, const Image& image) {
  State& s = *state_;
  if (image.width() != s.settings.width || image.height() != s.settings.height) {
    throw InputError(s.file.final_path() + ": frame " + std::to_string(frame) + " is " +
                     std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                     ", the video " + std::to_string(s.settings.width) + "x" +
                     std::to_string(s.settings.height));
  }
  s.encoder->encode(to_srgb8(image));
}

void VideoSink::finish() {
  State& s = *state_;
  if (s.finished) return;
  s.encoder->finish();
  s.file.commit();
  s.finished = true;
}

}  // namespace shutter
