#include "app/stop_signals.h"

#include <csignal>

#include "core/error.h"
#include "core/stop_request.h"
#include "io/pending_file.h"

namespace shutter {

namespace {

extern "C" void on_stop_signal(int signal) {
  if (!stop_requested()) {
    request_stop(signal);
    return;
  }
  remove_pending_files_now();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

void stop_if_requested(const std::string& output) {
  if (const int signal = stop_requested()) {
    throw Stopped(
        signal, "stopped by signal " + std::to_string(signal) + "; " + output + " was not written");
  }
}

void catch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace shutter
