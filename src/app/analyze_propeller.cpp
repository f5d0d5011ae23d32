// `shutter analyze propeller`: the blades' curve under a rolling shutter, against its
// closed-form prediction (analysis/blade_analyser.h).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/blade_analyser.h"
#include "analysis/wheel_analyser.h"
#include "app/commands.h"
#include "app/option_checks.h"
#include "app/readout_options.h"
#include "core/error.h"
#include "io/frame_source.h"
#include "io/output_check.h"
#include "io/whole_file.h"
#include "objects/scene_loader.h"

namespace shutter {

namespace {

struct PropellerOptions {
  std::string input;
  std::string scene;
  std::size_t wheel = 0;
  std::optional<double> shutter_angle;
  ReadoutOptions readout;
  std::int64_t first_frame = 0;
  std::string csv;
};

void run_propeller(const PropellerOptions& o) {
  if (!o.csv.empty()) check_can_write("--csv", o.csv);
  Scene scene = load_scene(o.scene);
  apply_readout_options(o.readout, scene);
  analysed_wheel(scene, o.wheel);  // refused before the input is opened
  const Shutter shutter =
      Shutter::from_angle(o.shutter_angle.value_or(scene.animation.shutter_angle));
  auto frames = open_frames(o.input);
  std::ostringstream csv;
  csv << "frame,row,blade,predicted_x,measured_x,deviation\n";
  std::printf("%6s %8s %12s %12s\n", "frame", "rows", "rms px", "max px");
  double squares = 0, worst = 0;
  std::size_t count = 0;
  std::int64_t frame = o.first_frame;
  for (auto image = frames->next(); image; image = frames->next(), ++frame) {
    const BladeAnalysis a = analyse_blades(*image, frame, scene, o.wheel, shutter);
    std::printf("%6lld %8zu %12.4f %12.4f\n", static_cast<long long>(frame), a.crossings.size(),
                a.rms_deviation, a.max_deviation);
    for (const BladeCrossing& c : a.crossings) {
      csv << frame << "," << c.row << "," << c.blade << "," << c.predicted << "," << c.measured
          << "," << c.measured - c.predicted << "\n";
    }
    squares += a.rms_deviation * a.rms_deviation * static_cast<double>(a.crossings.size());
    count += a.crossings.size();
    worst = std::max(worst, a.max_deviation);
  }
  if (count == 0) throw InputError(o.input + ": no blade crossed a row cleanly in any frame");
  std::printf("all: %zu row crossings, deviation from the prediction RMS %.4f px, max %.4f px\n",
              count, std::sqrt(squares / static_cast<double>(count)), worst);
  if (!o.csv.empty()) write_whole_file(o.csv, csv.str());
}

}  // namespace

void add_analyze_propeller(CLI::App& analyze, CommandAction& action) {
  auto o = std::make_shared<PropellerOptions>();
  CLI::App* cmd = analyze.add_subcommand(
      "propeller",
      "Where a wheel's straight blades cross each row under a rolling shutter, "
      "against the closed-form prediction");
  cmd->add_option("input", o->input, "Video or frame_%04d sequence")->required();
  cmd->add_option("--scene", o->scene, "The scene it shows")->required();
  cmd->add_option("--wheel", o->wheel, "Which wheel of the scene");
  cmd->add_option("--shutter-angle", o->shutter_angle,
                  "The render's shutter angle (default: the scene's)")
      ->check(number_in(0.0, 360.0));
  add_readout_options(*cmd, o->readout);
  cmd->add_option("--first-frame", o->first_frame, "Frame number of the first input frame");
  cmd->add_option("--csv", o->csv, "Also write every row crossing as CSV");
  cmd->callback([&action, o] { action = [o] { run_propeller(*o); }; });
}

}  // namespace shutter
