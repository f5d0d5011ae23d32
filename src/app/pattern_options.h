#pragma once

#include <CLI/CLI.hpp>

#include "sampling/pattern_factory.h"

namespace shutter {

// The options that choose and tune a sampling pattern, shared by every command that samples.
void add_pattern_options(CLI::App& command, PatternSpec& spec);

}  // namespace shutter
