#include "app/stop_signals.h"

#include <csignal>

namespace shutter {

namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");

// The first signal asks for a clean stop; the default action is restored so that a second
// one kills at once, for a user who will not wait for the frame in progress.
extern "C" void on_stop_signal(int signal) {
  requested.store(signal);
  std::signal(signal, SIG_DFL);
}

}  // namespace

const std::atomic<int>& stop_signal() { return requested; }

void catch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace shutter
