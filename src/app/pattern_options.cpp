#include "app/pattern_options.h"

namespace shutter {

void add_pattern_options(CLI::App& command, PatternSpec& spec) {
  command.add_option("--pattern", spec.name, "Sampling pattern. " + patterns().help())
      ->check(CLI::IsMember(patterns().names()))
      ->capture_default_str();
  command.add_flag("--padded", spec.padded,
                   "3D from the 2D pattern plus shuffled stratified time, instead of joint 3D");
  command.add_option("--jitter-extent", spec.jitter_extent,
                     "semi-jittered: jitter as a fraction of the stratum, in (0, 1)")
      ->capture_default_str();
  command.add_option("--poisson-radius", spec.poisson_radius,
                     "poisson-disk: minimum distance relative to the densest packing, in (0, 1]")
      ->capture_default_str();
  command.add_option("--poisson-time-scale", spec.poisson_time_scale,
                     "poisson-disk: weight of time in 3D distances")
      ->capture_default_str();
  command.add_option("--quality", spec.best_candidate_quality,
                     "best-candidate: candidates per accepted point, Mitchell's q")
      ->capture_default_str();
}

}  // namespace shutter
