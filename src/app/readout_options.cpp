#include "app/readout_options.h"

#include "app/option_checks.h"
#include "core/error.h"

namespace shutter {

void add_readout_options(CLI::App& command, ReadoutOptions& options) {
  command
      .add_option("--rolling-shutter", options.order,
                  "The order in which lines start their exposure (default: the scene's, else "
                  "none). " +
                      readout_orders().help())
      ->check(CLI::IsMember(readout_orders().names()));
  command
      .add_option("--rolling-duration", options.skew,
                  "Rolling shutter: from the first line's opening to one past the last's, as a "
                  "fraction of the frame interval (default: the scene's)")
      ->check(number_in(0.0, 1.0));
}

void apply_readout_options(const ReadoutOptions& options, Scene& scene) {
  Readout& r = scene.camera.readout;
  if (options.order) {
    if (*options.order != "none" && r.order == "none" && !options.skew) {
      throw InputError("--rolling-shutter " + *options.order +
                       " needs --rolling-duration, the readout's share of the frame interval "
                       "from 0 to 1");
    }
    r.order = *options.order;
    if (r.order == "none") r.skew = 0;
  }
  if (options.skew) r.skew = *options.skew;
  if (const std::string why = readout_problem(r, "--rolling-shutter", "--rolling-duration");
      !why.empty()) {
    throw InputError(scene.source + ": " + why);
  }
}

}  // namespace shutter
