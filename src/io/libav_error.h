#pragma once

#include <string>

namespace shutter {

// libav's text for an error code.
std::string libav_error_text(int code);
// Throws std::runtime_error "<what>: <libav's text>" when code < 0.
void check_libav(int code, const std::string& what);

}  // namespace shutter
