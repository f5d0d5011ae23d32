#include <limits>

#include "anim/frame_range.h"
#include "app/commands.h"
#include "app/option_checks.h"
#include "app/stop_signals.h"
#include "app/video_options.h"
#include "core/error.h"
#include "io/frame_source.h"
#include "io/make_sink.h"
#include "io/output_check.h"

namespace shutter {

namespace {

struct EncodeOptions {
  std::string input;
  std::string output;
  double fps = 0;
  VideoOptions video;
  std::string frames;
};

void run_encode(const EncodeOptions& o) {
  catch_stop_signals();
  check_can_write("-o", o.output);
  std::optional<ExpectedFrames> expected;
  if (!o.frames.empty()) {
    // The frame range syntax of render; no scene bounds it here.
    const FrameRange range =
        parse_frame_range(o.frames, std::numeric_limits<std::int32_t>::max(), "a frame pattern");
    expected = ExpectedFrames{range.first, range.last};
  }
  auto source = open_frames(o.input, expected);
  auto first = source->next();
  if (!first) throw InputError(o.input + ": no frames");
  const double fps = o.fps > 0 ? o.fps : (source->fps() > 0 ? source->fps() : 24.0);
  auto sink = make_sink(o.output, {.width = first->width(),
                                   .height = first->height(),
                                   .fps = fps,
                                   .crf = o.video.crf,
                                   .preset = o.video.preset});
  std::int64_t frame = 0;
  for (std::optional<Image> image = std::move(first); image; image = source->next()) {
    stop_if_requested(o.output);
    sink->write(frame++, *image);
  }
  stop_if_requested(o.output);
  sink->finish();
}

}  // namespace

void add_encode_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<EncodeOptions>();
  CLI::App* cmd =
      app.add_subcommand("encode", "Assemble an image sequence (or video) into a video");
  cmd->add_option("input", o->input, "Input: frames_%04d.png / .exr, or a video")->required();
  cmd->add_option("-o,--output", o->output, "Output video (.mp4 or .mkv) or image sequence")
      ->required();
  cmd->add_option("--fps", o->fps, "Frames per second (default: the input's, else 24)")
      ->check(number_in(0.001, 1000.0));
  add_video_options(*cmd, o->video);
  cmd->add_option("--frames", o->frames,
                  "Sequences: the frames A-B that must all be there (shards rendered apart)");
  cmd->callback([&action, o] { action = [o] { run_encode(*o); }; });
}

}  // namespace shutter
