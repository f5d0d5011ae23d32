#include "io/frame_source.h"

#include <filesystem>
#include <sstream>

#include "core/error.h"
#include "core/file_extension.h"
#include "core/srgb.h"
#include "io/frame_pattern.h"
#include "io/image_file.h"
#include "io/video_reader.h"

namespace shutter {

namespace {

class VideoFrames final : public FrameSource {
 public:
  explicit VideoFrames(const std::string& path) : reader_(open_video(path)) {}
  std::optional<Image> next() override {
    auto frame = reader_->next();
    if (!frame) return std::nullopt;
    return to_linear(frame->image);
  }
  double fps() const override { return reader_->fps(); }

 private:
  std::unique_ptr<VideoReader> reader_;
};

class SequenceFrames final : public FrameSource {
 public:
  explicit SequenceFrames(std::vector<FramePattern::Match> files) : files_(std::move(files)) {}
  std::optional<Image> next() override {
    if (index_ >= files_.size()) return std::nullopt;
    return read_image(files_[index_++].path);
  }
  double fps() const override { return 0; }

 private:
  std::vector<FramePattern::Match> files_;
  std::size_t index_ = 0;
};

std::vector<FramePattern::Match> checked_sequence(const FramePattern& pattern,
                                                  std::optional<ExpectedFrames> expected) {
  auto files = pattern.existing();
  if (expected) {
    std::erase_if(files, [&](const FramePattern::Match& m) {
      return m.frame < expected->first || m.frame > expected->last;
    });
  }
  if (files.empty()) throw InputError(pattern.text() + ": no frames match");
  std::ostringstream problems;
  std::size_t shown = 0;
  auto report = [&](const std::string& what) {
    if (shown++ < 20) problems << "\n  " << what;
  };
  // Frames expected before the first file and after the last count as gaps too.
  auto gap = [&](std::int64_t from, std::int64_t to) {
    for (std::int64_t f = from; f < to && shown <= 20; ++f) {
      report("frame " + std::to_string(f) + " missing: " + pattern.path(f));
    }
  };
  if (expected) gap(expected->first, files.front().frame);
  for (std::size_t i = 1; i < files.size(); ++i) {
    const std::int64_t prev = files[i - 1].frame, cur = files[i].frame;
    if (cur == prev) report("frame " + std::to_string(cur) + " twice: " + files[i - 1].path +
                            " and " + files[i].path);
    gap(prev + 1, cur);
  }
  if (expected) gap(files.back().frame + 1, expected->last + 1);
  if (shown) {
    const std::int64_t first = expected ? expected->first : files.front().frame;
    const std::int64_t last = expected ? expected->last : files.back().frame;
    throw InputError(pattern.text() + ": the sequence from frame " + std::to_string(first) +
                     " to " + std::to_string(last) + " is not complete:" + problems.str() +
                     (shown > 20 ? "\n  ..." : ""));
  }
  return files;
}

bool is_image_file(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  for (const char* e : {".exr", ".png", ".jpg", ".jpeg", ".tif", ".tiff", ".hdr"}) {
    if (ext == e) return true;
  }
  return false;
}

}  // namespace

std::unique_ptr<FrameSource> open_frames(const std::string& path,
                                         std::optional<ExpectedFrames> expected) {
  if (auto pattern = FramePattern::parse(path)) {
    return std::make_unique<SequenceFrames>(checked_sequence(*pattern, expected));
  }
  if (expected) throw InputError("--frames needs an image sequence such as frame_%04d.exr");
  if (is_image_file(path)) {
    return std::make_unique<SequenceFrames>(std::vector<FramePattern::Match>{{0, path}});
  }
  return std::make_unique<VideoFrames>(path);
}

}  // namespace shutter
