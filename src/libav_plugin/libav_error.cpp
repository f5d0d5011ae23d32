#include "libav_plugin/libav_error.h"

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <stdexcept>

#include "core/error.h"

namespace shutter {

std::string libav_error_text(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

void check_libav(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error(what + ": " + libav_error_text(code));
}

void check_libav_write(int code, const std::string& path) {
  if (code < 0) throw InputError("cannot write " + path + ": " + libav_error_text(code));
}

void quiet_libav_logs() { av_log_set_level(AV_LOG_WARNING); }

}  // namespace shutter
