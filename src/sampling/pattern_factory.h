#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sampling/pattern.h"

namespace shutter {

struct PatternSpec {
  std::string name = "jittered";
  int dims = 3;
};

// The CLI names of every pattern make_pattern() knows, in the order help text lists them.
const std::vector<std::string>& pattern_names();

// Throws InputError naming the valid choices when the name is unknown.
std::unique_ptr<Pattern> make_pattern(const PatternSpec& spec);

}  // namespace shutter
