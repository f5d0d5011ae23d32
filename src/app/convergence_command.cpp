#include <bit>
#include <cstdio>
#include <sstream>

#include "analysis/convergence.h"
#include "sampling/moving_bar.h"
#include "app/commands.h"
#include "app/option_checks.h"
#include "app/pattern_options.h"
#include "core/error.h"
#include "io/output_check.h"
#include "io/whole_file.h"

namespace shutter {

namespace {

struct ConvergenceOptions {
  PatternSpec pattern;
  bool all = false;
  int trials = 512;
  std::size_t n_min = 16, n_max = 4096;
  std::string csv;
  std::vector<double> speeds;  // the speed axis: the moving-bar model at each speed
  double bar_width = MovingBar{}.width;
  double bar_period = MovingBar{}.period;
};

// The speed axis: for each pattern asked for (one, or every one with --all) in each
// space-time mode, the moving bar's MSE curve at each speed, its slope and constant.
void run_speed_axis(const ConvergenceOptions& o) {
  std::vector<std::string> names{o.pattern.name};
  if (o.all) names = patterns().names();
  std::ostringstream csv;
  csv << "pattern,space_time,speed,slope,constant";
  for (std::size_t n = o.n_min; n <= o.n_max; n *= 2) csv << ",mse_" << n;
  csv << "\n";
  std::printf("%-24s %-8s %8s %8s %12s %12s\n", "pattern", "space", "speed", "slope", "constant",
              ("mse at " + std::to_string(o.n_max)).c_str());
  for (const std::string& name : names) {
    for (const std::string& mode : space_time_modes().names()) {
      PatternSpec spec = o.pattern;
      spec.name = name;
      spec.dims = 3;
      spec.space_time = space_time_modes().at(mode).mode;
      const auto pattern = make_pattern(spec);
      if (o.n_max > pattern->traits().max_points) {
        std::fprintf(stderr, "shutter: %s: skipped, it designs at most %zu points\n",
                     pattern->name().c_str(), pattern->traits().max_points);
        break;
      }
      for (const double speed : o.speeds) {
        const auto curve = moving_bar_curve(
            *pattern, {.speed = speed, .width = o.bar_width, .period = o.bar_period}, o.n_min,
            o.n_max, o.trials);
        std::printf("%-24s %-8s %8g %8.3f %12.4g %12.4g\n", name.c_str(), mode.c_str(), speed,
                    curve.slope, curve.constant, curve.points.back().mse);
        csv << name << "," << mode << "," << speed << "," << curve.slope << "," << curve.constant;
        for (const auto& point : curve.points) csv << "," << point.mse;
        csv << "\n";
      }
    }
  }
  if (!o.csv.empty()) write_whole_file(o.csv, csv.str());
}

// One row per pattern variant and integrand: the fitted slope and the MSE at each n.
void run_convergence(const ConvergenceOptions& o) {
  if (!o.csv.empty()) check_can_write("--csv", o.csv);
  // A slope is fitted to the n from --n-min doubling up to --n-max: it needs two of them.
  if (o.n_max < 2 * o.n_min) {
    throw InputError("convergence: --n-max (" + std::to_string(o.n_max) +
                     ") must be at least twice --n-min (" + std::to_string(o.n_min) +
                     "): a slope needs two sample counts");
  }
  if (o.bar_period > 0 && o.bar_period <= o.bar_width) {
    throw InputError(
        "convergence: --bar-period must exceed --bar-width, or be 0 for one bar: bars as wide "
        "as their spacing would touch");
  }
  if (!o.speeds.empty()) {
    run_speed_axis(o);
    return;
  }
  std::vector<PatternSpec> specs;
  if (o.all) {
    for (const auto& name : patterns().names()) {
      PatternSpec s = o.pattern;
      s.name = name;
      s.dims = 2;
      specs.push_back(s);
      s.dims = 3;
      specs.push_back(s);
      s.space_time = SpaceTime::Padded;
      specs.push_back(s);
    }
  } else {
    // A pattern asked for by name must reach --n-max.
    check_point_count(*make_pattern(o.pattern), o.n_max, "--n-max");
    specs.push_back(o.pattern);
  }
  std::ostringstream csv;
  csv << "pattern,dims,padded,integrand,slope";
  for (std::size_t n = o.n_min; n <= o.n_max; n *= 2) csv << ",mse_" << n;
  csv << "\n";
  std::printf("%-28s %-8s %s\n", "pattern", "edge", "slope");
  for (const PatternSpec& spec : specs) {
    const auto pattern = make_pattern(spec);
    // --all stops each pattern at the most points it designs in reasonable time (its cells
    // beyond stay empty).
    std::size_t n_max = o.n_max;
    while (n_max > pattern->traits().max_points) n_max /= 2;
    if (n_max < 2 * o.n_min) {
      std::fprintf(stderr, "shutter: %s: skipped, it designs at most %zu points\n",
                   pattern->name().c_str(), pattern->traits().max_points);
      continue;
    }
    const bool three = pattern->dimensions() == 3;
    const TestIntegrand f = three ? TestIntegrand::MovingDisk : TestIntegrand::StaticDisk;
    const auto curve = convergence_curve(*pattern, f, o.n_min, n_max, o.trials);
    const std::string label = pattern->name() + " " + (three ? "3D" : "2D");
    std::printf("%-28s %-8s %.3f\n", label.c_str(), three ? "moving" : "static", curve.slope);
    csv << spec.name << "," << pattern->dimensions() << ","
        << (spec.space_time == SpaceTime::Padded ? 1 : 0) << ","
        << (three ? "moving_disk" : "static_disk") << "," << curve.slope;
    for (std::size_t n = o.n_min; n <= o.n_max; n *= 2) {
      csv << ",";
      if (n <= n_max) csv << curve.points[std::bit_width(n / o.n_min) - 1].mse;
    }
    csv << "\n";
  }
  if (!o.csv.empty()) write_whole_file(o.csv, csv.str());
}

}  // namespace

void add_convergence_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<ConvergenceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "convergence",
      "MSE against n for a pattern integrating a disk (2D: static, 3D: moving), with its slope");
  add_pattern_options(*cmd, o->pattern);
  cmd->add_option("--dims", o->pattern.dims, "2 (static edge) or 3 (moving edge)")
      ->check(CLI::IsMember({2, 3}));
  cmd->add_flag("--all", o->all, "Every pattern in 2D, 3D and padded 3D");
  cmd->add_option("--trials", o->trials, "Pixels averaged per n")->check(whole_number(2, 1 << 20));
  cmd->add_option("--n-min", o->n_min, "Smallest n")->check(whole_number(1, 1 << 20));
  cmd->add_option("--n-max", o->n_max, "Largest n (doubling from --n-min)")
      ->check(whole_number(1, 1 << 20));
  cmd->add_option("--csv", o->csv, "Also write the curves as CSV");
  cmd->add_option("--speeds", o->speeds,
                  "Instead, the speed axis: a bar crossing the pixel at each of these speeds "
                  "(sample-domain widths per shutter), in every --space-time mode")
      ->delimiter(',')
      ->check(number_in(0.0, 1024.0));
  cmd->add_option("--bar-width", o->bar_width, "The speed axis' bar, in sample-domain widths")
      ->check(number_in(0.01, 100.0))
      ->capture_default_str();
  cmd->add_option("--bar-period", o->bar_period,
                  "The speed axis' bar repeated this far apart along its motion, in sample-domain "
                  "widths (0: one bar)")
      ->check(number_in(0.0, 1000.0))
      ->capture_default_str();
  cmd->callback([&action, o] { action = [o] { run_convergence(*o); }; });
}

}  // namespace shutter
