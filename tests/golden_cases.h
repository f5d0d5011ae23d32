#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace shutter::testing {

// One line of tests/golden/cases.txt: a short low-resolution sequence and how far its frames
// may move before the regression test calls it broken.
struct GoldenCase {
  std::string name;
  std::string scene;   // file stem under scenes/
  std::string frames;  // A-B
  int spp = 1;
  double shutter_angle = 0;
  double rmse_tolerance = 0;              // per frame, against the golden frame
  double failing_fraction_tolerance = 0;  // of pixels differing by more than pixel_tolerance
  std::optional<double> exact_tolerance;  // per frame, against the exact reference

  static constexpr double pixel_tolerance = 0.1;
  static constexpr int width = 96, height = 54;
  static constexpr std::uint64_t seed = 1;

  // The arguments of shutter that render this case's frames (all but -o).
  std::string render_arguments() const;
  std::string golden_directory() const;  // tests/golden/<name>
};

std::vector<GoldenCase> read_golden_cases();

// How GoogleTest names a case in its messages.
inline void PrintTo(const GoldenCase& c, std::ostream* out) { *out << c.name; }  // throws with the line on a malformed file

}  // namespace shutter::testing
