#include "io/pending_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace shutter {

PendingFile::PendingFile(std::string final_path)
    : final_(std::move(final_path)), temp_(final_ + ".partial-" + std::to_string(::getpid())) {}

PendingFile::~PendingFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void PendingFile::commit() {
  if (std::rename(temp_.c_str(), final_.c_str()) != 0) {
    throw InputError("cannot write " + final_ + ": " + std::strerror(errno));
  }
  committed_ = true;
}

}  // namespace shutter
