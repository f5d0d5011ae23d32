#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "render/adaptive_settings.h"

namespace shutter {

// The options of `--integrator adaptive`, as typed; settings() checks and resolves them.
struct AdaptiveOptions {
  std::string refiner = "corners";
  std::string criteria = "contrast,object,signature";
  std::string contrast = "0.4,0.3,0.6";
  double variance_threshold = 0.01;
  int max_level = 3;
  int min_level = 0;
  bool jitter_initial = false;
  int max_instants = 16;
  int initial_spp = 4;
  int max_spp = 64;
  std::string refinement_map;

  AdaptiveSettings settings() const;  // throws InputError naming the option
};

void add_adaptive_options(CLI::App& command, AdaptiveOptions& options);

}  // namespace shutter
