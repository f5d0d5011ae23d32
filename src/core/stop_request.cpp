#include "core/stop_request.h"

#include <atomic>

namespace shutter {

namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");

}  // namespace

int stop_requested() {
  return requested.load(std::memory_order_relaxed);
}

void request_stop(int signal) {
  requested.store(signal, std::memory_order_relaxed);
}

}  // namespace shutter
