#pragma once

#include <chrono>
#include <cstdint>

#include "anim/sequence_renderer.h"

namespace shutter {

// One self-rewriting line on a terminal: frame, samples per second, estimated time left.
// Silent when stderr is not a terminal or when asked to be quiet, so logs stay clean.
class ProgressLine {
 public:
  ProgressLine(bool quiet, std::int64_t total_frames);
  ~ProgressLine();
  void update(const FrameRecord& record);

 private:
  bool enabled_;
  std::int64_t total_;
  std::uint64_t samples_ = 0;
  double render_seconds_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace shutter
