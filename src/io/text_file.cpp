#include "io/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/error.h"
#include "io/pending_file.h"

namespace shutter {

void write_text_file(const std::string& path, const std::string& text) {
  PendingFile pending(path);
  {
    std::ofstream out(pending.temp_path(), std::ios::binary);
    out << text;
    out.close();
    if (!out) throw InputError("cannot write " + path + ": " + std::strerror(errno));
  }
  pending.commit();
}

}  // namespace shutter
