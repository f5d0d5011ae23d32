#pragma once

#include <string>

namespace shutter {

// libav's text for an error code.
std::string libav_error_text(int code);
// Throws std::runtime_error "<what>: <libav's text>" when code < 0.
void check_libav(int code, const std::string& what);

// libav's codecs report statistics at info level on every file (libx264 a screenful): keep
// warnings and errors only. Called by every reader and writer; idempotent.
void quiet_libav_logs();

}  // namespace shutter
