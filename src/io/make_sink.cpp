#include "io/make_sink.h"

#include <filesystem>

#include "core/error.h"
#include "io/image_sequence_sink.h"

namespace shutter {

std::unique_ptr<FrameSink> make_sink(const std::string& path, const VideoSettings& video) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (auto pattern = FramePattern::parse(path)) {
    if (ext != ".exr" && ext != ".png") {
      throw InputError(path + ": image sequences are .exr (linear float) or .png (sRGB 8-bit)");
    }
    return std::make_unique<ImageSequenceSink>(*pattern);
  }
  if (ext == ".mp4") return std::make_unique<VideoSink>(path, VideoCodec::H264, video);
  if (ext == ".mkv") return std::make_unique<VideoSink>(path, VideoCodec::Ffv1, video);
  throw InputError(path +
                   ": output must be a video (.mp4 H.264, .mkv lossless FFV1) or an image "
                   "sequence with a frame number (name_%04d.exr, name_%04d.png)");
}

}  // namespace shutter
