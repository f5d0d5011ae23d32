#include "app/shutter_curve_file.h"

#include <charconv>
#include <fstream>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace shutter {

namespace {

constexpr std::size_t max_curve_bytes = 1 << 20;

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

bool parse_number(std::string_view text, double& out) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && error == std::errc() && end == text.data() + text.size();
}

}  // namespace

ShutterCurve read_shutter_curve(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("--shutter-curve " + path + ": cannot open the file");
  std::vector<CurvePoint> points;
  std::vector<int> lines;  // each point's line, for messages
  std::string line;
  int number = 0;
  std::size_t bytes = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    bytes += line.size() + 1;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (bytes > max_curve_bytes) {
      throw InputError(where + "the file is larger than " + std::to_string(max_curve_bytes) +
                       " bytes; a shutter curve needs a few dozen lines");
    }
    const std::string_view text = trimmed(line);
    if (text.empty() || text.front() == '#') continue;
    const auto comma = text.find(',');
    CurvePoint p{};
    if (comma == std::string_view::npos || !parse_number(text.substr(0, comma), p.tau) ||
        !parse_number(text.substr(comma + 1), p.weight)) {
      if (header_allowed) {
        header_allowed = false;
        continue;
      }
      throw InputError(where + "expected tau,weight: two numbers separated by a comma");
    }
    header_allowed = false;
    if (points.size() == max_curve_points) {
      throw InputError(where + "more than " + std::to_string(max_curve_points) + " points");
    }
    points.push_back(p);
    lines.push_back(number);
  }
  if (const auto problem = ShutterCurve::problem(points)) {
    const std::string at =
        problem->point < lines.size() ? ":" + std::to_string(lines[problem->point]) : "";
    throw InputError(path + at + ": " + problem->message);
  }
  return ShutterCurve(std::move(points));
}

}  // namespace shutter
