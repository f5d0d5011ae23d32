#pragma once

#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace shutter::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(SHUTTER_SOURCE_DIR) + "/" + relative;
}

// A fresh directory under the system's temporary folder, removed with the object.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs the shutter binary with `arguments` (shell-quoted by the caller), after the shell
// commands in `setup` (resource limits, signal dispositions) when given.
CommandResult run_shutter(const std::string& arguments, const std::string& setup = "");

// A one-wheel orthographic scene at the origin, 8 spokes, turning at `speed` rev/s.
Scene wheel_scene(double speed, int width = 64, int height = 36);

}  // namespace shutter::testing
