#pragma once

#include <memory>
#include <mutex>
#include <vector>

namespace shutter {

// Buffers kept from one use to the next, so that each frame need not fault in fresh pages for
// large working memory. Each take() hands out a buffer no one else holds, so frames rendered
// at the same time each get their own: the pool caches memory, never results.
template <class T>
class ScratchPool {
 public:
  // A buffer on loan; it goes back to the pool when the lease ends.
  class Lease {
   public:
    Lease(ScratchPool& pool, std::unique_ptr<T> buffer) : pool_(pool), buffer_(std::move(buffer)) {}
    ~Lease() { pool_.give_back(std::move(buffer_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;

    T& operator*() const { return *buffer_; }
    T* operator->() const { return buffer_.get(); }

   private:
    ScratchPool& pool_;
    std::unique_ptr<T> buffer_;
  };

  Lease take() {
    std::lock_guard lock(mutex_);
    if (free_.empty()) return Lease(*this, std::make_unique<T>());
    std::unique_ptr<T> buffer = std::move(free_.back());
    free_.pop_back();
    return Lease(*this, std::move(buffer));
  }

 private:
  void give_back(std::unique_ptr<T> buffer) {
    std::lock_guard lock(mutex_);
    free_.push_back(std::move(buffer));
  }

  std::mutex mutex_;
  std::vector<std::unique_ptr<T>> free_;
};

}  // namespace shutter
