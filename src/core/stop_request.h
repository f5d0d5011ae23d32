#pragma once

#include <exception>

namespace shutter {

// A request that the work in progress stop, made by the first SIGINT or SIGTERM
// (app/stop_signals.h). It is honoured between frames and inside them, by every tile and
// every exact pixel, so that a frame in progress stops within a moment however long it would
// have run; the frame is abandoned and nothing of it written.
int stop_requested();           // the signal's number, or 0
void request_stop(int signal);  // async-signal-safe

// Thrown out of a frame whose work saw a stop request; render_sequence() catches it.
class FrameAbandoned : public std::exception {
 public:
  const char* what() const noexcept override { return "frame abandoned at a stop request"; }
};

inline void abandon_frame_if_stop_requested() {
  if (stop_requested()) throw FrameAbandoned();
}

}  // namespace shutter
