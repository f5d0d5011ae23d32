#include "io/background_sink.h"

namespace shutter {

BackgroundSink::BackgroundSink(std::unique_ptr<FrameSink> inner)
    : inner_(std::move(inner)), worker_([this] { run(); }) {}

BackgroundSink::~BackgroundSink() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void BackgroundSink::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return next_ || closing_; });
    if (!next_) return;  // closing, nothing left in line
    Pending frame = std::move(*next_);
    next_.reset();
    busy_ = true;
    changed_.notify_all();  // room in line for the next frame
    lock.unlock();
    std::exception_ptr error;
    try {
      inner_->take_frame(frame.frame, std::move(frame.rendered));
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (error && !error_) error_ = error;
    changed_.notify_all();
  }
}

void BackgroundSink::drain(std::unique_lock<std::mutex>& lock) {
  changed_.wait(lock, [this] { return (!next_ && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void BackgroundSink::write(std::int64_t frame, const Image& image) { take(frame, image); }

void BackgroundSink::take(std::int64_t frame, Image image) {
  take_frame(frame, {.beauty = std::move(image), .passes = {}});
}

void BackgroundSink::take_frame(std::int64_t frame, RenderedFrame rendered) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !next_ || error_; });
  if (error_) std::rethrow_exception(error_);
  next_.emplace(Pending{frame, std::move(rendered)});
  changed_.notify_all();
}

void BackgroundSink::finish() {
  std::unique_lock lock(mutex_);
  drain(lock);
  lock.unlock();
  inner_->finish();
}

}  // namespace shutter
