#include "render/part.h"

namespace shutter {

std::string matte_name(const std::string& part_name) {
  std::string out;
  out.reserve(part_name.size());
  for (std::size_t i = 0; i < part_name.size(); ++i) {
    const char c = part_name[i];
    if (c == '[') continue;
    if (c == ']') {
      if (i + 1 < part_name.size() && part_name[i + 1] == '.') {
        out += '/';
        ++i;
      }
      continue;
    }
    out += c;
  }
  return out;
}

std::shared_ptr<const std::vector<std::string>> matte_names(const std::vector<Part>& parts) {
  auto names = std::make_shared<std::vector<std::string>>(1);
  for (const Part& part : parts) {
    if (names->size() <= part.object_id) names->resize(part.object_id + 1);
    (*names)[part.object_id] = matte_name(part.name);
  }
  return names;
}

}  // namespace shutter
