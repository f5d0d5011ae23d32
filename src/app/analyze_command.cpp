#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/fence_analyser.h"
#include "analysis/temporal_alias.h"
#include "analysis/wheel_analyser.h"
#include "app/commands.h"
#include "app/number_list.h"
#include "app/option_checks.h"
#include "core/error.h"
#include "io/frame_source.h"
#include "io/output_check.h"
#include "io/whole_file.h"
#include "objects/scene_loader.h"
#include "objects/wheel.h"

namespace shutter {

namespace {

struct AnalyzeOptions {
  std::string input;
  std::string scene;
  std::size_t wheel = 0;
  std::string center;
  double radius = 0, inner = 0;
  int spokes = 8;
  double fps = 0;
  std::int64_t first_frame = 0;
  std::string window;
  double period = 0;
  std::string csv;
};

// A ring the analyser can sample: finite, inner inside outer, and wholly inside the frame (a
// ring off the frame measured "0 rev/s" from nothing, and a NaN radius crashed).
void check_ring(const WheelRing& r, int width, int height) {
  const bool finite = std::isfinite(r.center_x) && std::isfinite(r.center_y) &&
                      std::isfinite(r.inner_radius) && std::isfinite(r.outer_radius);
  if (!finite || !(r.inner_radius >= 0 && r.inner_radius < r.outer_radius)) {
    throw InputError("analyze wheel: the ring needs finite radii with 0 <= --inner < --radius");
  }
  if (r.center_x - r.outer_radius < 0 || r.center_x + r.outer_radius > width ||
      r.center_y - r.outer_radius < 0 || r.center_y + r.outer_radius > height) {
    throw InputError("analyze wheel: the ring (centre " + std::to_string(r.center_x) + "," +
                     std::to_string(r.center_y) + ", radius " + std::to_string(r.outer_radius) +
                     ") does not lie inside the " + std::to_string(width) + "x" +
                     std::to_string(height) + " frame");
  }
}

// --fps: 0 takes the scene's or the video's rate; anything else must be a real rate.
void check_fps(double fps) {
  if (fps != 0 && !(fps >= 0.001 && fps <= 1000)) {
    throw InputError("analyze wheel: --fps must be from 0.001 to 1000");
  }
}

void run_wheel(const AnalyzeOptions& o) {
  check_fps(o.fps);
  if (!o.csv.empty()) check_can_write("--csv", o.csv);
  auto frames = open_frames(o.input);
  auto first = frames->next();
  if (!first) throw InputError(o.input + ": no frames");
  std::optional<Scene> scene;
  WheelRing ring;
  if (!o.scene.empty()) {
    scene = load_scene(o.scene);
    ring = ring_for_wheel(*scene, o.wheel, first->width(), first->height());
  } else {
    if (o.center.empty() || o.radius <= 0) {
      throw InputError("analyze wheel: give --scene, or --center X,Y and --radius R");
    }
    parse_numbers("--center", o.center, &ring.center_x, &ring.center_y);
    ring.outer_radius = o.radius;
    ring.inner_radius = o.inner > 0 ? o.inner : 0.3 * o.radius;
    ring.spokes = o.spokes;
  }
  check_ring(ring, first->width(), first->height());
  const double fps = o.fps > 0 ? o.fps
                     : scene   ? scene->animation.fps
                               : (frames->fps() > 0 ? frames->fps() : 24);
  WheelTracker tracker(ring, fps);
  std::ostringstream csv;
  // contrast_db and noise_db are of a modulation depth of 1 (a sinusoid from black to twice
  // its mean); an apparent speed is readable where the contrast is over
  // SpokeMeasurement::readable_factor times the noise's, and printed as "-" where not.
  csv << "frame,true_speed,predicted_speed,apparent_speed,contrast,contrast_db,noise_db,"
         "readable\n";
  std::printf("%6s %10s %10s %10s %10s\n", "frame", "true", "predicted", "apparent", "contrast");
  std::printf("%6s %10s %10s %10s %10s\n", "", "rev/s", "rev/s", "rev/s", "dB of full");
  std::int64_t frame = o.first_frame;
  for (auto image = std::move(first); image; image = frames->next(), ++frame) {
    const WheelMotion m = tracker.add(*image);
    std::string truth = "", predicted = "";
    if (scene) {
      // The speed in the middle of the step from the previous frame, where the step is measured
      // (at the frame itself for the first).
      const double t = (static_cast<double>(frame) - (m.apparent_speed ? 0.5 : 0.0)) / fps;
      const Wheel& w = *scene->all<Wheel>().at(o.wheel);
      const double speed = w.speed_at(t, scene->duration());
      truth = std::to_string(speed);
      predicted = std::to_string(apparent_wheel_speed(speed, w.spokes, fps));
    }
    const std::string apparent = m.apparent_speed ? std::to_string(*m.apparent_speed) : "";
    const bool readable = m.spokes.readable();
    std::printf("%6lld %10s %10s %10s %10.2f\n", static_cast<long long>(frame),
                truth.substr(0, 8).c_str(), predicted.substr(0, 8).c_str(),
                readable ? apparent.substr(0, 8).c_str() : "-", contrast_db(m.spokes.contrast));
    csv << frame << "," << truth << "," << predicted << "," << apparent << "," << m.spokes.contrast
        << "," << contrast_db(m.spokes.contrast) << "," << contrast_db(m.spokes.noise_contrast)
        << "," << (readable ? 1 : 0) << "\n";
  }
  if (!o.csv.empty()) write_whole_file(o.csv, csv.str());
}

void run_fence(const AnalyzeOptions& o) {
  if (!o.csv.empty()) check_can_write("--csv", o.csv);
  FenceWindow window;
  if (o.window.empty() || !(o.period > 0 && std::isfinite(o.period))) {
    throw InputError("analyze fence: give --window X0,Y0,X1,Y1 and --period P (pixels)");
  }
  parse_numbers("--window", o.window, &window.x0, &window.y0, &window.x1, &window.y1);
  window.period = o.period;
  auto frames = open_frames(o.input);
  FenceTracker tracker(window);
  std::ostringstream csv;
  csv << "frame,mean,apparent_shift,mean_change\n";
  std::printf("%6s %10s %12s %12s\n", "frame", "mean", "shift px", "change");
  std::int64_t frame = o.first_frame;
  while (auto image = frames->next()) {
    FenceMotion m;
    try {
      m = tracker.add(*image);
    } catch (const std::invalid_argument& e) {
      throw InputError("analyze fence: --window " + o.window + ": " + e.what());
    }
    auto text = [](const std::optional<double>& v) {
      return v ? std::to_string(*v) : std::string();
    };
    std::printf("%6lld %10.5f %12s %12s\n", static_cast<long long>(frame), m.mean,
                text(m.apparent_shift).c_str(), text(m.mean_change).c_str());
    csv << frame << "," << m.mean << "," << text(m.apparent_shift) << "," << text(m.mean_change)
        << "\n";
    ++frame;
  }
  std::printf("flicker (RMS of the mean's frame-to-frame change): %.6g\n", tracker.flicker());
  if (!o.csv.empty()) write_whole_file(o.csv, csv.str());
}

}  // namespace

void add_analyze_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand("analyze", "Measure apparent motion in frames or a video");
  cmd->require_subcommand(1);
  CLI::App* wheel = cmd->add_subcommand(
      "wheel", "Apparent rotation and spoke contrast of a wheel, frame by frame");
  wheel->add_option("input", o->input, "Video or frame_%04d sequence")->required();
  wheel->add_option("--scene", o->scene,
                    "The scene it shows: finds the wheel and adds true and predicted speeds");
  wheel->add_option("--wheel", o->wheel, "Which wheel of the scene");
  wheel->add_option("--center", o->center, "Wheel centre X,Y in pixels (without --scene)");
  wheel->add_option("--radius", o->radius, "Outer radius of the ring to sample, pixels");
  wheel->add_option("--inner", o->inner, "Inner radius of the ring (default 0.3 x radius)");
  wheel->add_option("--spokes", o->spokes, "Spoke count")->check(whole_number(1, 1024));
  wheel->add_option("--fps", o->fps, "Frame rate (default: the scene's or the video's)");
  wheel->add_option("--first-frame", o->first_frame, "Frame number of the first input frame");
  wheel->add_option("--csv", o->csv, "Also write the table as CSV");
  wheel->callback([&action, o] { action = [o] { run_wheel(*o); }; });
  CLI::App* fence = cmd->add_subcommand(
      "fence", "Apparent shift and flicker of a periodic pattern in a window, frame by frame");
  fence->add_option("input", o->input, "Video or frame_%04d sequence")->required();
  fence->add_option("--window", o->window, "X0,Y0,X1,Y1 in pixels")->required();
  fence->add_option("--period", o->period, "The pattern's period along x, pixels")->required();
  fence->add_option("--first-frame", o->first_frame, "Frame number of the first input frame");
  fence->add_option("--csv", o->csv, "Also write the table as CSV");
  fence->callback([&action, o] { action = [o] { run_fence(*o); }; });
  add_analyze_propeller(*cmd, action);
}

}  // namespace shutter
