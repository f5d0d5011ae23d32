#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <span>
#include <string>

#include "app/child_process.h"
#include "core/image.h"
#include "filter/shutter.h"
#include "scene/scene.h"

namespace shutter::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(SHUTTER_SOURCE_DIR) + "/" + relative;
}

// A file's bytes, all of them ("" for a file that cannot be read).
std::string read_file(const std::filesystem::path& path);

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

using CommandResult = ChildProcess;

// Runs the shutter binary with `arguments` (shell-quoted by the caller), after the shell
// commands in `setup` (resource limits, signal dispositions) when given.
CommandResult run_shutter(const std::string& arguments, const std::string& setup = "");
// Runs a shell command, its stderr with its stdout.
CommandResult run_command(const std::string& shell_command);

// Runs shutter and expects it to refuse the input: exit status 2 and a message saying `says`.
inline CommandResult expect_refused(const std::string& arguments, const std::string& says) {
  const auto r = run_shutter(arguments);
  EXPECT_EQ(r.status, 2) << arguments << "\n" << r.output;
  EXPECT_NE(r.output.find(says), std::string::npos) << arguments << "\n" << r.output;
  return r;
}

// Whether counts that should each be `expected` pass a chi-square test at the bound the
// statistical tests use: the degrees of freedom (counts - 1) plus six standard deviations, so
// that a fixed-seed test fails only on a real departure.
inline bool chi_square_passes(std::span<const double> counts, double expected) {
  double chi_square = 0;
  for (double c : counts) chi_square += (c - expected) * (c - expected) / expected;
  const double dof = static_cast<double>(counts.size() - 1);
  return chi_square < dof + 6 * std::sqrt(2 * dof);
}

// A one-wheel orthographic scene at the origin, 8 spokes, turning at `speed` rev/s.
Scene wheel_scene(double speed, int width = 64, int height = 36);

// Frame `frame` of the scene at its camera's resolution, `spp` Sobol' points a pixel (as
// space-time cubes, the library's default), through `shutter` and a box filter.
Image sobol_frame(const Scene& scene, const Shutter& shutter, std::int64_t frame, int spp);

}  // namespace shutter::testing
