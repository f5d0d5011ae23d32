#include <algorithm>
#include <vector>

#include "app/commands.h"
#include "core/error.h"
#include "io/frame_source.h"
#include "io/make_sink.h"

namespace shutter {

namespace {

struct MontageOptions {
  std::vector<std::string> inputs;
  std::string output;
  double fps = 0;
  int crf = 18;
};

// Panels left to right, top-aligned, on black.
Image side_by_side(const std::vector<Image>& panels) {
  int width = 0, height = 0;
  for (const Image& p : panels) {
    width += p.width();
    height = std::max(height, p.height());
  }
  Image out(width + width % 2, height + height % 2);  // even, for H.264
  int x0 = 0;
  for (const Image& p : panels) {
    for (int y = 0; y < p.height(); ++y) {
      std::copy(&p.at(0, y), &p.at(0, y) + p.width(), &out.at(x0, y));
    }
    x0 += p.width();
  }
  return out;
}

void run_montage(const MontageOptions& o) {
  std::vector<std::unique_ptr<FrameSource>> sources;
  for (const auto& input : o.inputs) sources.push_back(open_frames(input));
  const double fps = o.fps > 0 ? o.fps : (sources[0]->fps() > 0 ? sources[0]->fps() : 24.0);
  std::unique_ptr<FrameSink> sink;
  for (std::int64_t frame = 0;; ++frame) {
    std::vector<Image> panels;
    for (std::size_t i = 0; i < sources.size(); ++i) {
      if (auto image = sources[i]->next()) panels.push_back(std::move(*image));
    }
    if (panels.empty()) break;
    if (panels.size() != sources.size()) {
      throw InputError("montage: the inputs have different frame counts (one ended at frame " +
                       std::to_string(frame) + ")");
    }
    const Image composed = side_by_side(panels);
    if (!sink) {
      sink = make_sink(o.output, {.width = composed.width(),
                                  .height = composed.height(),
                                  .fps = fps,
                                  .crf = o.crf});
    }
    sink->write(frame, composed);
  }
  if (!sink) throw InputError("montage: the inputs have no frames");
  sink->finish();
}

}  // namespace

void add_montage_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<MontageOptions>();
  CLI::App* cmd = app.add_subcommand("montage", "Put videos or sequences side by side in one video");
  cmd->add_option("inputs", o->inputs, "Inputs, left to right (videos or frame_%04d patterns)")
      ->required();
  cmd->add_option("-o,--output", o->output, "Output video or image sequence")->required();
  cmd->add_option("--fps", o->fps, "Frames per second (default: the first input's)")
      ->check(CLI::Range(0.001, 1000.0));
  cmd->add_option("--crf", o->crf, "H.264 quality, 0 (best) to 51")->check(CLI::Range(0, 51));
  cmd->callback([&action, o] { action = [o] { run_montage(*o); }; });
}

}  // namespace shutter
