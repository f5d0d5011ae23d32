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
  double variance_threshold = AdaptiveSettings{}.criteria.variance_threshold;
  int max_level = AdaptiveSettings{}.max_level;
  int min_level = AdaptiveSettings{}.min_level;
  bool jitter_initial = AdaptiveSettings{}.jitter_initial;
  int max_instants = AdaptiveSettings{}.max_instants;
  int initial_spp = AdaptiveSettings{}.initial_spp;
  int max_spp = AdaptiveSettings{}.max_spp;
  std::string refinement_map;

  AdaptiveSettings settings() const;  // throws InputError naming the option
};

void add_adaptive_options(CLI::App& command, AdaptiveOptions& options);

}  // namespace shutter
