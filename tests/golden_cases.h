#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace shutter::testing {

// One line of tests/golden/cases.txt: a short low-resolution sequence, the arguments that
// render it (the one place they are written: scripts/update-golden.sh reads the same line),
// and how far a frame that is no longer bit-identical lies from its golden one.
struct GoldenCase {
  std::string name;
  std::vector<std::string> arguments;     // of `shutter render`, the scene first, no -o
  double rmse_tolerance = 0;              // per frame: the seed-to-seed noise
  double failing_fraction_tolerance = 0;  // of pixels differing by more than pixel_tolerance
  std::optional<double> exact_tolerance;  // per frame, against the exact reference

  static constexpr double pixel_tolerance = 0.1;

  // The value after `option` in the arguments; throws when there is none.
  const std::string& option(const std::string& option) const;
  std::int64_t first_frame() const;
  std::int64_t last_frame() const;
  // The command line of shutter for these frames (all but -o), the scene made absolute.
  std::string render_command() const;
  std::string golden_directory() const;  // tests/golden/<name>
};

// Throws with the line on a malformed file.
std::vector<GoldenCase> read_golden_cases();

// The CPU the goldens were rendered on (tests/golden/cpu.txt, written by
// scripts/update-golden.sh), and this machine's, both as /proc/cpuinfo names them: vendor and
// model. Embree's kernels start from the CPU's approximate reciprocal (rcpps), whose last bits
// differ between CPU designs, so a ray that grazes an edge may hit on one and miss on another:
// frames are bit-identical on the goldens' CPU, and only within the seed noise elsewhere.
std::string golden_cpu();
std::string this_cpu();

// How GoogleTest names a case in its messages.
inline void PrintTo(const GoldenCase& c, std::ostream* out) {
  *out << c.name;
}

}  // namespace shutter::testing
