#pragma once

#include <atomic>

namespace shutter {

// SIGINT and SIGTERM set this to the signal's number instead of killing the process, so a
// render can stop between frames with its finished output intact and its partial output gone.
const std::atomic<int>& stop_signal();
void catch_stop_signals();

}  // namespace shutter
