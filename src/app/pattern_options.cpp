#include "app/pattern_options.h"

namespace shutter {

void add_pattern_options(CLI::App& command, PatternSpec& spec) {
  // The commands sample the way the bench finds best (docs/performance.md); the library makes
  // what it is asked. Set before the option is made, whose help captures the default then.
  spec.name = "auto";
  spec.space_time = SpaceTime::Motion;
  command.add_option("--pattern", spec.name, "Sampling pattern. " + patterns().help())
      ->check(CLI::IsMember(patterns().names()))
      ->capture_default_str();
  auto* space_time =
      command
          .add_option_function<std::string>(
              "--space-time",
              [&spec](const std::string& name) {
                spec.space_time = space_time_modes().at(name).mode;
              },
              "How 3D points spread over space and shutter time. " + space_time_modes().help())
          ->check(CLI::IsMember(space_time_modes().names()))
          ->default_str("motion");
  command
      .add_flag_callback(
          "--padded", [&spec] { spec.space_time = SpaceTime::Padded; },
          "The same as --space-time padded")
      ->excludes(space_time);
  command
      .add_option("--jitter-extent", spec.jitter_extent,
                  "semi-jittered: jitter as a fraction of the stratum, in (0, 1)")
      ->capture_default_str();
  command
      .add_option("--poisson-radius", spec.poisson_radius,
                  "poisson-disk: minimum distance relative to the densest packing, in (0, 1]")
      ->capture_default_str();
  command
      .add_option("--poisson-time-scale", spec.poisson_time_scale,
                  "poisson-disk: weight of time in 3D distances")
      ->capture_default_str();
  command
      .add_option("--quality", spec.best_candidate_quality,
                  "best-candidate: candidates per accepted point, Mitchell's q")
      ->capture_default_str();
}

}  // namespace shutter
