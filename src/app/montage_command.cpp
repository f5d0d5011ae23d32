#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "app/commands.h"
#include "app/number_list.h"
#include "app/option_checks.h"
#include "app/panel_readouts.h"
#include "app/stop_signals.h"
#include "app/video_options.h"
#include "core/error.h"
#include "io/frame_source.h"
#include "io/make_sink.h"
#include "io/output_check.h"
#include "io/text_overlay.h"

namespace shutter {

namespace {

struct MontageOptions {
  std::vector<std::string> inputs;
  std::vector<std::string> labels;
  std::string readout_scene;
  std::string fence_window;
  double fence_period = 12;
  int columns = 0;
  std::string output;
  double fps = 0;
  VideoOptions video;
};

constexpr Color label_color{1.0f, 0.85f, 0.3f};
constexpr Color readout_color{0.9f, 0.9f, 0.9f};
constexpr int label_size = 18;
constexpr int gutter = 8;  // pixels of black between panels, so that no two read as one
// Text sits on a band of the picture darkened to this share of its light: the label's
// luminance (0.84) against at most 0.1 under it, a WCAG contrast over 5.9:1 on any picture.
constexpr float band_light = 0.1f;

// Panels in a grid, row by row, each cell as large as the largest panel, gutters between, on
// black.
Image grid(const std::vector<Image>& panels, int columns) {
  int cell_w = 0, cell_h = 0;
  for (const Image& p : panels) {
    cell_w = std::max(cell_w, p.width());
    cell_h = std::max(cell_h, p.height());
  }
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const int width = columns * cell_w + (columns - 1) * gutter;
  const int height = rows * cell_h + (rows - 1) * gutter;
  Image out(width + width % 2, height + height % 2);  // even, for H.264
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int x0 = static_cast<int>(i) % columns * (cell_w + gutter),
              y0 = static_cast<int>(i) / columns * (cell_h + gutter);
    for (int y = 0; y < panels[i].height(); ++y) {
      std::copy(&panels[i].at(0, y), &panels[i].at(0, y) + panels[i].width(), &out.at(x0, y0 + y));
    }
  }
  return out;
}

// A line of text on a darkened band across the panel, rows [top, top + size + 12).
void draw_on_band(Image& panel, int top, const std::string& text, int size, Color color) {
  for (int y = std::max(top, 0); y < std::min(top + size + 12, panel.height()); ++y) {
    for (int x = 0; x < panel.width(); ++x) panel.at(x, y) = panel.at(x, y) * band_light;
  }
  draw_text(panel, 10, top + 3, text, size, color);
}

// The readout the options ask for: of a wheel scene, of a fence window, or none.
std::unique_ptr<PanelReadout> make_readout(const MontageOptions& o, std::size_t panels) {
  if (!o.readout_scene.empty() && !o.fence_window.empty()) {
    throw InputError("montage: give --readout or --fence-window, not both");
  }
  if (!o.readout_scene.empty()) return std::make_unique<WheelReadout>(o.readout_scene, panels);
  if (o.fence_window.empty()) return nullptr;
  FenceWindow window{.period = o.fence_period};
  // The fence tracker refuses a window that is empty or leaves the frame, on the first frame.
  parse_numbers("--fence-window", o.fence_window, &window.x0, &window.y0, &window.x1, &window.y1);
  return std::make_unique<FenceReadout>(window, panels);
}

void run_montage(const MontageOptions& o) {
  catch_stop_signals();
  check_can_write("-o", o.output);
  if (!o.labels.empty() && o.labels.size() != o.inputs.size()) {
    throw InputError("montage: give one --label per input, or none");
  }
  std::vector<std::unique_ptr<FrameSource>> sources;
  for (const auto& input : o.inputs) sources.push_back(open_frames(input));
  const double fps = o.fps > 0 ? o.fps : (sources[0]->fps() > 0 ? sources[0]->fps() : 24.0);
  // More columns than panels would only add empty ones: at most one row.
  const int panel_count = static_cast<int>(sources.size());
  const int columns = o.columns > 0 ? std::min(o.columns, panel_count) : panel_count;
  const std::unique_ptr<PanelReadout> readout = make_readout(o, sources.size());
  std::unique_ptr<FrameSink> sink;
  for (std::int64_t frame = 0;; ++frame) {
    stop_if_requested(o.output);
    std::vector<Image> panels;
    for (auto& source : sources) {
      if (auto image = source->next()) panels.push_back(std::move(*image));
    }
    if (panels.empty()) break;
    if (panels.size() != sources.size()) {
      throw InputError("montage: the inputs have different frame counts (one ended at frame " +
                       std::to_string(frame) + ")");
    }
    for (std::size_t i = 0; i < panels.size(); ++i) {
      // Measure before drawing, so the labels never disturb the analyser.
      const std::string reading = readout ? readout->line(i, panels[i], frame) : "";
      if (readout) readout->mark(panels[i]);
      if (!o.labels.empty()) draw_on_band(panels[i], 0, o.labels[i], label_size, label_color);
      if (readout) {
        draw_on_band(panels[i], panels[i].height() - label_size - 10, reading, label_size - 2,
                     readout_color);
      }
    }
    const Image composed = grid(panels, columns);
    if (!sink) {
      sink = make_sink(o.output, {.width = composed.width(),
                                  .height = composed.height(),
                                  .fps = fps,
                                  .crf = o.video.crf,
                                  .preset = o.video.preset});
    }
    sink->write(frame, composed);
  }
  if (!sink) throw InputError("montage: the inputs have no frames");
  sink->finish();
}

}  // namespace

void add_montage_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<MontageOptions>();
  CLI::App* cmd =
      app.add_subcommand("montage", "Put videos or sequences side by side in one video");
  cmd->add_option("inputs", o->inputs, "Inputs, in reading order (videos or frame_%04d patterns)")
      ->required();
  cmd->add_option("-o,--output", o->output, "Output video or image sequence")->required();
  cmd->add_option("--label", o->labels, "A caption for each input, in order (repeat it)");
  cmd->add_option("--columns", o->columns, "Panels per row (default: all in one row)")
      ->check(whole_number(1, 64));
  cmd->add_option(
      "--readout", o->readout_scene,
      "A wheel scene: write its true speed and the speed each panel appears to turn at");
  cmd->add_option("--fence-window", o->fence_window,
                  "X0,Y0,X1,Y1: outline this window on each panel and write the pickets' apparent "
                  "motion in it and its flicker (shutter analyze fence)");
  cmd->add_option("--fence-period", o->fence_period, "The pickets' period in the window, pixels")
      ->check(number_in(1, 1e4))
      ->capture_default_str();
  cmd->add_option("--fps", o->fps, "Frames per second (default: the first input's)")
      ->check(number_in(0.001, 1000.0));
  add_video_options(*cmd, o->video);
  cmd->callback([&action, o] { action = [o] { run_montage(*o); }; });
}

}  // namespace shutter
