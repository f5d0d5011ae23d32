#pragma once

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "io/frame_sink.h"

namespace shutter {

// Writes frames to another sink on a thread of its own, so that encoding a frame overlaps
// rendering the next instead of leaving the render's cores idle while it runs. take() keeps the
// frame (write() keeps a copy) and returns at once unless the previous frame is still waiting
// (then it waits: at most two frames are held, the one being written and the one next in
// line). An error of the inner sink is thrown by the next take(), write() or finish().
// Destroyed before finish(), it completes the frames it holds and leaves the inner sink
// unfinished, which writes nothing half-done.
class BackgroundSink final : public FrameSink {
 public:
  explicit BackgroundSink(std::unique_ptr<FrameSink> inner);
  ~BackgroundSink() override;

  void write(std::int64_t frame, const Image& image) override;
  void take(std::int64_t frame, Image image) override;
  void take_frame(std::int64_t frame, RenderedFrame rendered) override;
  void finish() override;

 private:
  struct Pending {
    std::int64_t frame;
    RenderedFrame rendered;
  };
  void run();
  // Waits until no frame is in line or in flight; rethrows the inner sink's error.
  void drain(std::unique_lock<std::mutex>& lock);

  std::unique_ptr<FrameSink> inner_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Pending> next_;  // in line
  bool busy_ = false;            // a frame is being written
  bool closing_ = false;
  std::exception_ptr error_;
  std::thread worker_;  // last: starts once everything it reads exists
};

}  // namespace shutter
