#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace shutter {

// --rolling-shutter and --rolling-duration: the scene's readout, replaced half by half.
struct ReadoutOptions {
  std::optional<std::string> order;
  std::optional<double> skew;
};

void add_readout_options(CLI::App& command, ReadoutOptions& options);

// The scene's readout with the options' in its place; a rolling order needs a skew from one
// or the other. InputError naming the option for one that cannot be.
void apply_readout_options(const ReadoutOptions& options, Scene& scene);

}  // namespace shutter
