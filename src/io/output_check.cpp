#include "io/output_check.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "io/frame_pattern.h"

namespace shutter {

namespace {

// Permission bits do not bind root and say nothing of a read-only file system, so the folder
// is asked the real question: whether a new file can be made there.
bool folder_takes_new_file(const std::filesystem::path& folder, int& error) {
  const std::string probe = (folder / (".shutter-probe-" + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    error = errno;
    return false;
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

}  // namespace

void check_can_write(const std::string& option, const std::string& path) {
  const auto pattern = FramePattern::parse(path);
  const std::filesystem::path file = pattern ? pattern->path(0) : path;
  const std::string where = option + " " + path + ": ";
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(where + "is a directory; give a file name");
  }
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
  if (!std::filesystem::is_directory(folder, ec)) {
    throw InputError(where + "the folder " + folder.string() + " does not exist");
  }
  if (int error = 0; !folder_takes_new_file(folder, error)) {
    throw InputError(where + "cannot write in " + folder.string() + ": " + std::strerror(error));
  }
}

}  // namespace shutter
