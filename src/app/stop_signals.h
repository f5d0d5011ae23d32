#pragma once

#include <string>

namespace shutter {

// Makes SIGINT and SIGTERM request a stop (core/stop_request.h) instead of killing the
// process, so that a command stops within a moment with its finished output intact and its
// partial output gone. A second signal, for a user who will not wait even that long, removes
// the partial files at once and then kills.
void catch_stop_signals();

// Throws Stopped when a stop has been requested, saying that `output` was not written: for
// the commands that write one file from many frames (encode, montage), between frames.
void stop_if_requested(const std::string& output);

}  // namespace shutter
