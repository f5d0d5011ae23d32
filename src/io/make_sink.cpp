#include "io/make_sink.h"

#include <filesystem>

#include "core/error.h"
#include "core/file_extension.h"
#include "io/image_sequence_sink.h"

namespace shutter {

namespace {

std::unique_ptr<FrameSink> image_sequence(const std::string& path, const VideoSettings&) {
  return std::make_unique<ImageSequenceSink>(*FramePattern::parse(path));
}

template <VideoCodec codec>
std::unique_ptr<FrameSink> video(const std::string& path, const VideoSettings& settings) {
  return std::make_unique<VideoSink>(path, codec, settings);
}

std::string kinds_help() {
  std::string out;
  for (const OutputKind& k : output_kinds()) out += (out.empty() ? "" : ", ") + k.help;
  return out;
}

}  // namespace

const NamedTable<OutputKind>& output_kinds() {
  static const NamedTable<OutputKind> table(
      "output",
      {{".mp4", "name.mp4 (H.264)", false, video<VideoCodec::H264>},
       {".mkv", "name.mkv (lossless FFV1)", false, video<VideoCodec::Ffv1>},
       {".exr", "name_%04d.exr (linear float images)", true, image_sequence},
       {".png", "name_%04d.png (sRGB 8-bit images)", true, image_sequence}});
  return table;
}

std::unique_ptr<FrameSink> make_sink(const std::string& path, const VideoSettings& video) {
  const std::string ext = lowercase_extension(path);
  const bool numbered = FramePattern::parse(path).has_value();
  if (!output_kinds().contains(ext) || output_kinds().at(ext).sequence != numbered) {
    throw InputError(path + ": output must be one of " + kinds_help());
  }
  return output_kinds().at(ext).make(path, video);
}

}  // namespace shutter
