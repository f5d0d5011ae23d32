#include "app/video_options.h"

#include "app/option_checks.h"

namespace shutter {

void add_video_options(CLI::App& command, VideoOptions& options) {
  command.add_option("--crf", options.crf, "H.264 quality, 0 (best) to 51")
      ->check(whole_number(0, 51));
  command.add_option("--x264-preset", options.preset, "H.264 encoding speed against file size")
      ->capture_default_str()
      ->check(CLI::IsMember({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                             "slow", "slower", "veryslow"}));
}

}  // namespace shutter
