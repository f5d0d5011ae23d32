#pragma once

#include <string>

namespace shutter {

// libav's text for an error code.
std::string libav_error_text(int code);
// Throws std::runtime_error "<what>: <libav's text>" when code < 0.
void check_libav(int code, const std::string& what);
// For writes to the output file: a failure there (a full disk, a file size limit) is the
// user's to fix, so it is an InputError "cannot write <path>: <libav's text>".
void check_libav_write(int code, const std::string& path);

// libav's codecs report statistics at info level on every file (libx264 a screenful): keep
// warnings and errors only. Called by every reader and writer; idempotent.
void quiet_libav_logs();

}  // namespace shutter
