#include "app/progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace shutter {

ProgressLine::ProgressLine(bool quiet, std::int64_t total_frames)
    : enabled_(!quiet && ::isatty(STDERR_FILENO)),
      total_(total_frames),
      start_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() {
  if (enabled_) std::fputc('\n', stderr);
}

void ProgressLine::update(const FrameRecord& record) {
  samples_ += record.render.samples;
  render_seconds_ += record.render.seconds;
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::int64_t done = record.index + 1;
  const auto eta = static_cast<long>(elapsed / static_cast<double>(done) *
                                     static_cast<double>(total_ - done));
  const double rate = render_seconds_ > 0 ? samples_ / render_seconds_ / 1e6 : 0;
  std::fprintf(stderr, "\rframe %lld (%lld/%lld)  %.1f Msamples/s  ETA %ld:%02ld:%02ld   ",
               static_cast<long long>(record.frame), static_cast<long long>(done),
               static_cast<long long>(total_), rate, eta / 3600, eta / 60 % 60, eta % 60);
  std::fflush(stderr);
}

}  // namespace shutter
