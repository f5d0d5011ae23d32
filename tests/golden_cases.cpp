#include "golden_cases.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "test_support.h"

namespace shutter::testing {

const std::string& GoldenCase::option(const std::string& option) const {
  const auto it = std::find(arguments.begin(), arguments.end(), option);
  if (it == arguments.end() || it + 1 == arguments.end()) {
    throw std::runtime_error("golden case " + name + " gives no " + option);
  }
  return *(it + 1);
}

std::int64_t GoldenCase::first_frame() const {
  return std::stoll(option("--frames"));
}

std::int64_t GoldenCase::last_frame() const {
  const std::string& frames = option("--frames");
  return std::stoll(frames.substr(frames.find('-') + 1));
}

std::string GoldenCase::render_command() const {
  std::string command = "render " + source_path(arguments.front());
  for (std::size_t i = 1; i < arguments.size(); ++i) command += " " + arguments[i];
  return command + " -q";
}

std::string GoldenCase::golden_directory() const {
  return source_path("tests/golden/" + name);
}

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
    fields >> c.name >> c.rmse_tolerance >> c.failing_fraction_tolerance >> exact;
    for (std::string word; fields >> word;) c.arguments.push_back(word);
    if (!fields.eof() || c.arguments.empty()) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": malformed case");
    }
    if (exact != "-") c.exact_tolerance = std::stod(exact);
    c.first_frame();  // every case names its frames
    cases.push_back(c);
  }
  return cases;
}

std::string golden_cpu() {
  std::ifstream in(source_path("tests/golden/cpu.txt"));
  std::string cpu;
  std::getline(in, cpu);
  return cpu;
}

// "vendor_id family F model M": the fields that tell one CPU design from another, in the
// format scripts/update-golden.sh writes.
std::string this_cpu() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, vendor, family, model;
  auto value = [&] { return line.substr(line.find(':') + 2); };
  while (std::getline(in, line) && line.find(':') != std::string::npos) {
    if (line.starts_with("vendor_id")) vendor = value();
    if (line.starts_with("cpu family")) family = value();
    if (line.starts_with("model\t")) model = value();
  }
  return vendor + " family " + family + " model " + model;
}

}  // namespace shutter::testing
