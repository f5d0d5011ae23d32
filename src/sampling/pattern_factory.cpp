#include "sampling/pattern_factory.h"

#include "core/error.h"
#include "sampling/jittered_pattern.h"
#include "sampling/random_pattern.h"

namespace shutter {

const std::vector<std::string>& pattern_names() {
  static const std::vector<std::string> names = {"random", "jittered"};
  return names;
}

std::unique_ptr<Pattern> make_pattern(const PatternSpec& spec) {
  if (spec.dims != 2 && spec.dims != 3) {
    throw InputError("pattern dimensions must be 2 or 3, not " + std::to_string(spec.dims));
  }
  if (spec.name == "random") return std::make_unique<RandomPattern>(spec.dims);
  if (spec.name == "jittered") return std::make_unique<JitteredPattern>(spec.dims);
  std::string choices;
  for (const auto& n : pattern_names()) choices += (choices.empty() ? "" : ", ") + n;
  throw InputError("unknown pattern '" + spec.name + "' (choose one of: " + choices + ")");
}

}  // namespace shutter
