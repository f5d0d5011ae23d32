#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/named_table.h"
#include "io/frame_pattern.h"
#include "io/frame_sink.h"
#include "io/video_sink.h"

namespace shutter {

// An output kind, named by its file extension: whether it is a numbered image sequence
// (name_%04d.exr) or one video file, its help line, and its sink.
struct OutputKind {
  std::string name;  // ".mp4"
  std::string help;
  bool sequence = false;
  std::function<std::unique_ptr<FrameSink>(const std::string& path, const VideoSettings&)> make;
};

const NamedTable<OutputKind>& output_kinds();

// The sink a path asks for, by its extension; an InputError listing the kinds for any other,
// or for a sequence without a frame number or a video with one.
std::unique_ptr<FrameSink> make_sink(const std::string& path, const VideoSettings& video);

}  // namespace shutter
