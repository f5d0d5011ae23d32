#include "golden_cases.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "test_support.h"

namespace shutter::testing {

std::string GoldenCase::render_arguments() const {
  std::ostringstream args;
  args << "render " << source_path("scenes/" + scene + ".toml") << " --resolution " << width << "x" << height
       << " --frames " << frames << " --spp " << spp << " --shutter-angle " << shutter_angle
       << " --pattern jittered --seed " << seed << " -q";
  return args.str();
}

std::string GoldenCase::golden_directory() const { return source_path("tests/golden/" + name); }

std::vector<GoldenCase> read_golden_cases() {
  const std::string path = source_path("tests/golden/cases.txt");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<GoldenCase> cases;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    GoldenCase c;
    std::string exact;
    fields >> c.name >> c.scene >> c.frames >> c.spp >> c.shutter_angle >> c.rmse_tolerance >>
        c.failing_fraction_tolerance >> exact;
    if (!fields) throw std::runtime_error(path + ":" + std::to_string(number) + ": malformed case");
    if (exact != "-") c.exact_tolerance = std::stod(exact);
    cases.push_back(c);
  }
  return cases;
}

}  // namespace shutter::testing
