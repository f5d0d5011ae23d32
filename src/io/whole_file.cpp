#include "io/whole_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/error.h"
#include "io/pending_file.h"

namespace shutter {

void write_whole_file(const std::string& path, std::string_view contents) {
  PendingFile pending(path);
  {
    std::ofstream out(pending.temp_path(), std::ios::binary);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw InputError("cannot write " + path + ": " + std::strerror(errno));
  }
  pending.commit();
}

}  // namespace shutter
