#include "app/adaptive_options.h"

#include <sstream>

#include "app/number_list.h"
#include "app/option_checks.h"
#include "core/error.h"
#include "render/integrator_registry.h"

namespace shutter {

AdaptiveSettings AdaptiveOptions::settings() const {
  AdaptiveSettings s;
  s.refiner = refiner;
  RefinementCriteria& c = s.criteria;
  for (const CriterionEntry& entry : shutter::criteria()) c.*entry.flag = false;
  std::istringstream names(criteria);
  for (std::string name; std::getline(names, name, ',');) {
    if (name != "none") c.*shutter::criteria().at(name).flag = true;
  }
  parse_numbers("--contrast", contrast, &c.contrast_threshold.r, &c.contrast_threshold.g,
                &c.contrast_threshold.b);
  for (float t : {c.contrast_threshold.r, c.contrast_threshold.g, c.contrast_threshold.b}) {
    if (!(t >= 0 && t <= 1)) throw InputError("--contrast " + contrast + ": each from 0 to 1");
  }
  c.variance_threshold = variance_threshold;
  s.max_level = max_level;
  s.min_level = min_level;
  s.jitter_initial = jitter_initial;
  s.max_instants = max_instants;
  s.initial_spp = initial_spp;
  s.max_spp = max_spp;
  s.record_map = !refinement_map.empty();
  return s;
}

void add_adaptive_options(CLI::App& cmd, AdaptiveOptions& o) {
  cmd.add_option("--refiner", o.refiner, "adaptive: " + refiners().help())
      ->check(CLI::IsMember(refiners().names()))
      ->capture_default_str();
  cmd.add_option("--criteria", o.criteria,
                 "adaptive: what makes samples disagree, any of these, comma-separated, or "
                 "none. " +
                     criteria().help())
      ->capture_default_str();
  cmd.add_option("--contrast", o.contrast, "adaptive: contrast thresholds R,G,B (Mitchell's)")
      ->capture_default_str();
  cmd.add_option("--variance-threshold", o.variance_threshold,
                 "adaptive: largest standard error of the mean luminance left alone")
      ->check(number_in(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--max-level", o.max_level, "corners: deepest level, squares of 2^-L pixel")
      ->check(whole_number(0, max_refinement_level))
      ->capture_default_str();
  cmd.add_option("--min-level", o.min_level,
                 "corners: level every pixel is split to in the initial phase")
      ->check(whole_number(0, max_refinement_level))
      ->capture_default_str();
  cmd.add_flag("--jitter-initial", o.jitter_initial,
               "corners: jitter the initial samples off the lattice");
  cmd.add_option("--max-instants", o.max_instants,
                 "corners: instants each lattice point integrates the shutter over, at most, a "
                 "power of two (1: one instant a point)")
      ->check(CLI::IsMember({1, 2, 4, 8, 16, 32, 64}))
      ->capture_default_str();
  cmd.add_option("--initial-spp", o.initial_spp, "progressive: points per pixel to start with")
      ->check(whole_number(1, 5))
      ->capture_default_str();
  cmd.add_option("--max-spp", o.max_spp, "progressive: points per pixel at most")
      ->check(whole_number(1, 1 << 16))
      ->capture_default_str();
  cmd.add_option("--refinement-map", o.refinement_map,
                 "adaptive: write where and how deep refinement went (map_%04d.png per frame)");
}

}  // namespace shutter
