#include <tbb/global_control.h>
#include <tbb/info.h>

#include <charconv>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "anim/sequence_renderer.h"
#include "app/adaptive_options.h"
#include "app/commands.h"
#include "app/option_checks.h"
#include "app/pattern_options.h"
#include "app/progress_line.h"
#include "app/readout_options.h"
#include "app/shutter_curve_file.h"
#include "app/stop_signals.h"
#include "app/video_options.h"
#include "core/error.h"
#include "core/file_extension.h"
#include "core/pass_set.h"
#include "core/stop_request.h"
#include "io/background_sink.h"
#include "io/frame_pattern.h"
#include "io/image_file.h"
#include "io/make_sink.h"
#include "io/output_check.h"
#include "io/whole_file.h"
#include "objects/scene_loader.h"
#include "render/embree_device.h"
#include "render/integrator_registry.h"
#include "render/scene_geometry.h"
#include "sampling/pattern_factory.h"

namespace shutter {

namespace {

struct RenderOptions {
  std::string scene;
  std::string output;
  std::string frames;
  std::string resolution;
  int spp = 16;
  PatternSpec pattern;
  std::optional<double> shutter_angle;
  std::optional<double> shutter_open, shutter_close;
  std::optional<std::string> shutter_shape;
  std::string shutter_curve;
  double shutter_ramp = 0.25;
  ReadoutOptions readout;
  std::string integrator = "pattern";
  std::string passes = "beauty";
  double tolerance = 1e-5;
  double taa_blend = 0.1;
  std::string filter = "box";
  std::optional<double> filter_radius;
  std::uint64_t seed = 0;
  int threads = 0;
  std::string embree_isa = "native";
  bool quiet = false;
  std::string stats;
  VideoOptions video;
  bool resume = false;
  AdaptiveOptions adaptive;
};

std::pair<int, int> parse_resolution(const std::string& text) {
  // from_chars, not sscanf: "4294967360x36" overflowed into 64x36 without a word.
  auto dimension = [&](std::string_view part) {
    int value = 0;
    const auto [stop, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    const bool whole = !part.empty() && error == std::errc() && stop == part.data() + part.size();
    return whole && value >= 1 && value <= 8192 ? value : 0;
  };
  const auto x = text.find_first_of("xX");
  const int w = x == std::string::npos ? 0 : dimension(std::string_view(text).substr(0, x));
  const int h = x == std::string::npos ? 0 : dimension(std::string_view(text).substr(x + 1));
  if (w == 0 || h == 0) {
    throw InputError("--resolution " + text + ": expected WxH, each a whole number from 1 to 8192");
  }
  return {w, h};
}

nlohmann::json frame_json(const FrameRecord& r) {
  return {{"frame", r.frame},
          {"samples", r.render.samples},
          {"render_seconds", r.render.seconds},
          {"write_seconds", r.write_seconds},
          {"build_seconds", r.render.build_seconds},
          {"tile_thread_seconds", r.render.tile_seconds},
          {"pattern_thread_seconds", r.render.pattern_seconds},
          {"pattern_share",
           r.render.tile_seconds > 0 ? r.render.pattern_seconds / r.render.tile_seconds : 0},
          {"short_pixels", r.render.short_pixels},
          {"possible_samples", r.render.possible_samples},
          {"samples_per_second", r.render.seconds > 0 ? r.render.samples / r.render.seconds : 0}};
}

// When the shutter opens and closes, and how it passes light meanwhile: --shutter-curve, else
// --shutter-shape, else the scene's shutter_curve, else the box.
Shutter render_shutter(const RenderOptions& o, const Scene& scene) {
  double open = 0, close = scene.animation.shutter_angle / 360;
  if (o.shutter_open || o.shutter_close) {
    if (o.shutter_angle) throw InputError("give --shutter-angle or --shutter-open/--shutter-close");
    open = o.shutter_open.value_or(0);
    close = o.shutter_close.value_or(open);
    if (close < open) throw InputError("--shutter-close must not come before --shutter-open");
  } else if (o.shutter_angle) {
    close = *o.shutter_angle / 360;
  }
  if (!o.shutter_curve.empty()) {
    if (o.shutter_shape) throw InputError("give --shutter-shape or --shutter-curve, not both");
    return Shutter(open, close, read_shutter_curve(o.shutter_curve));
  }
  if (!o.shutter_shape && !scene.animation.shutter_curve.empty()) {
    return Shutter(open, close, ShutterCurve(curve_points(scene.animation.shutter_curve)));
  }
  return Shutter(open, close, shutter_shapes().at(o.shutter_shape.value_or("box")).shape,
                 o.shutter_ramp);
}

// The frames of the range, less those already complete on disk when resuming. Files appear only
// when complete (written under a temporary name, then renamed), so existing means finished; a
// finished frame of another size is another render's, and resuming would mix the two.
std::vector<std::int64_t> frames_to_render(const RenderOptions& o, const FrameRange& range,
                                           const RenderSettings& settings) {
  const auto pattern = FramePattern::parse(o.output);
  if (o.resume && !pattern) {
    throw InputError("--resume needs an image-sequence output such as frame_%04d.exr");
  }
  std::vector<std::int64_t> frames;
  for (std::int64_t f = range.first; f <= range.last; ++f) {
    if (o.resume && std::filesystem::exists(pattern->path(f))) {
      const auto [w, h] = read_image_size(pattern->path(f));
      if (w != settings.width || h != settings.height) {
        throw InputError("--resume: " + pattern->path(f) + " is " + std::to_string(w) + "x" +
                         std::to_string(h) + " but this render is " +
                         std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                         ": it belongs to another render");
      }
      continue;
    }
    frames.push_back(f);
  }
  return frames;
}

RenderSettings render_settings(const RenderOptions& o, const Scene& scene) {
  RenderSettings settings;
  std::tie(settings.width, settings.height) =
      o.resolution.empty() ? std::pair{scene.camera.width, scene.camera.height}
                           : parse_resolution(o.resolution);
  settings.samples_per_pixel = o.spp;
  settings.seed = o.seed;
  settings.shutter = render_shutter(o, scene);
  settings.passes = parse_passes(o.passes);
  if (settings.passes.any() &&
      !(FramePattern::parse(o.output) && lowercase_extension(o.output) == ".exr")) {
    throw InputError("--passes " + o.passes + ": passes are written beside the beauty in " +
                     "multi-layer EXRs: give -o name_%04d.exr (" + o.output +
                     " cannot hold them; `shutter encode` makes a video of the EXRs' beauty)");
  }
  return settings;
}

void check_refinement_map(const RenderOptions& o, std::size_t frame_count) {
  if (o.adaptive.refinement_map.empty()) return;
  if (!integrators().at(o.integrator).maps_refinement) {
    throw InputError("--refinement-map needs --integrator adaptive");
  }
  if (!FramePattern::parse(o.adaptive.refinement_map) && frame_count > 1) {
    throw InputError("--refinement-map " + o.adaptive.refinement_map +
                     ": give a pattern such as map_%04d.png for more than one frame");
  }
}

// What --stats reports: every frame's record and the run's totals.
struct RunStats {
  nlohmann::json frames = nlohmann::json::array();
  std::uint64_t samples = 0;
  double seconds = 0, tile_seconds = 0, pattern_seconds = 0;

  void add(const FrameRecord& r) {
    samples += r.render.samples;
    seconds += r.render.seconds;
    tile_seconds += r.render.tile_seconds;
    pattern_seconds += r.render.pattern_seconds;
    frames.push_back(frame_json(r));
  }

  nlohmann::json totals() const {
    return {{"frames", frames.size()},
            {"samples", samples},
            {"render_seconds", seconds},
            {"pattern_share", tile_seconds > 0 ? pattern_seconds / tile_seconds : 0},
            {"samples_per_second", seconds > 0 ? samples / seconds : 0}};
  }
};

void write_stats(const RenderOptions& o, const IntegratorSetup& setup, int threads,
                 const RunStats& run) {
  const RenderSettings& s = setup.settings;
  const nlohmann::json stats = {
      {"scene", o.scene},
      {"output", o.output},
      {"resolution", {s.width, s.height}},
      {"integrator", o.integrator},
      {"passes", o.passes},
      {"spp", s.samples_per_pixel},
      {"pattern", integrators().at(o.integrator).uses_pattern ? nlohmann::json(setup.pattern.name())
                                                              : nlohmann::json()},
      {"space_time", integrators().at(o.integrator).uses_pattern
                         ? nlohmann::json(space_time_name(o.pattern.space_time))
                         : nlohmann::json()},
      {"shutter_open", s.shutter.open()},
      {"shutter_close", s.shutter.close()},
      {"shutter_shape", s.shutter.curved() ? "curve" : o.shutter_shape.value_or("box")},
      {"rolling_shutter", setup.geometry.scene().camera.readout.order},
      {"rolling_duration", setup.geometry.scene().camera.readout.skew},
      {"filter", setup.filter.name()},
      {"filter_radius", setup.filter.radius()},
      {"seed", s.seed},
      {"threads", threads},
      {"frames", run.frames},
      {"total", run.totals()}};
  write_whole_file(o.stats, stats.dump(2) + "\n");
}

[[noreturn]] void report_stop(const RenderOptions& o, const SequenceResult& result) {
  const int signal = stop_requested();
  const bool sequence = FramePattern::parse(o.output).has_value();
  throw Stopped(signal,
                "stopped by signal " + std::to_string(signal) + " after " +
                    std::to_string(result.frames_written) + " frames; " +
                    (sequence ? "the finished frames are complete, --resume renders the rest"
                              : o.output + " was not written"));
}

// Each output must be writable, and outputs that name the same file would overwrite each
// other, whichever finished last.
void check_outputs(const RenderOptions& o) {
  const std::pair<const char*, std::string> outputs[] = {
      {"-o", o.output}, {"--refinement-map", o.adaptive.refinement_map}, {"--stats", o.stats}};
  for (const auto& [option, path] : outputs) {
    if (!path.empty()) check_can_write(option, path);
  }
  for (std::size_t i = 0; i < std::size(outputs); ++i) {
    for (std::size_t j = i + 1; j < std::size(outputs); ++j) {
      const auto& [a, path_a] = outputs[i];
      const auto& [b, path_b] = outputs[j];
      if (path_a.empty() || path_b.empty()) continue;
      if (std::filesystem::absolute(path_a).lexically_normal() ==
          std::filesystem::absolute(path_b).lexically_normal()) {
        throw InputError(std::string(a) + " and " + b + " both name " + path_a);
      }
    }
  }
}

void run_render(const RenderOptions& o) {
  // First of all, so that a signal at any moment after this finds the handler: a SIGTERM
  // between opening the output and rendering once killed the process and left the partial file.
  catch_stop_signals();
  check_outputs(o);
  Scene scene = load_scene(o.scene);
  apply_readout_options(o.readout, scene);
  const RenderSettings settings = render_settings(o, scene);
  const std::vector<std::int64_t> frames =
      frames_to_render(o, parse_frame_range(o.frames, scene.animation.frames), settings);
  check_refinement_map(o, frames.size());
  const auto pattern = make_pattern(o.pattern);
  const auto filter = make_filter(o.filter, o.filter_radius);

  const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  EmbreeDevice device(o.embree_isa);
  const SceneGeometry geometry(device, scene);
  if (integrators().at(o.integrator).traces_rays) geometry.check_motion(settings.shutter, frames);
  const IntegratorSetup setup{.geometry = geometry,
                              .pattern = *pattern,
                              .filter = *filter,
                              .settings = settings,
                              .adaptive = o.adaptive.settings(),
                              .tolerance = o.tolerance,
                              .taa_blend = o.taa_blend};
  const auto renderer = make_integrator(o.integrator, setup);
  renderer->check_frames(frames);
  auto sink = std::make_unique<BackgroundSink>(make_sink(o.output, {.width = settings.width,
                                                                    .height = settings.height,
                                                                    .fps = scene.animation.fps,
                                                                    .crf = o.video.crf,
                                                                    .preset = o.video.preset}));

  const auto map_pattern = FramePattern::parse(o.adaptive.refinement_map);
  ProgressLine progress(o.quiet, static_cast<std::int64_t>(frames.size()));
  RunStats run;
  const SequenceResult result =
      render_sequence(*renderer, frames, *sink, [&](const FrameRecord& r) {
        progress.update(r);
        if (!o.adaptive.refinement_map.empty()) {
          write_image(map_pattern ? map_pattern->path(r.frame) : o.adaptive.refinement_map,
                      r.render.refinement_map);
        }
        // Kept only when asked for, so that a long render's memory does not grow with it.
        if (!o.stats.empty()) run.add(r);
      });
  if (result.stopped) report_stop(o, result);
  if (!o.stats.empty()) write_stats(o, setup, threads, run);
}

}  // namespace

void add_render_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene's frames to a video or images");
  cmd->add_option("scene", o->scene, "Scene file (TOML)")->required();
  cmd->add_option("-o,--output", o->output,
                  "Output: out.mp4 (H.264), out.mkv (lossless FFV1), frame_%04d.exr or .png")
      ->required();
  cmd->add_option("--frames", o->frames, "Frames A-B or A (default: all)");
  cmd->add_option("--resolution", o->resolution, "WxH (default: the scene's)");
  cmd->add_option("--spp", o->spp, "Samples per pixel")->check(whole_number(1, 1 << 20));
  add_pattern_options(*cmd, o->pattern);
  cmd->add_option("--shutter-angle", o->shutter_angle,
                  "Shutter angle in degrees, 0 = instantaneous (default: the scene's)")
      ->check(number_in(0.0, 360.0));
  cmd->add_option("--shutter-open", o->shutter_open,
                  "When the shutter opens, as a fraction of the frame interval after the frame "
                  "(alone: an instantaneous shutter at that time)")
      ->check(number_in(-4.0, 4.0));
  cmd->add_option("--shutter-close", o->shutter_close,
                  "When it closes (may reach beyond the frame interval; alone: it opens at 0)")
      ->check(number_in(-4.0, 4.0));
  cmd->add_option(
         "--shutter-shape", o->shutter_shape,
         "Shutter shape (default: box, or the scene's shutter_curve). " + shutter_shapes().help())
      ->check(CLI::IsMember(shutter_shapes().names()));
  cmd->add_option("--shutter-curve", o->shutter_curve,
                  "A measured shutter curve instead of a shape: a CSV file of tau,weight lines, "
                  "tau rising from 0 (opening) to 1 (closing), weights piecewise linear between");
  cmd->add_option("--shutter-ramp", o->shutter_ramp,
                  "trapezoid: each ramp's share of the open interval, in (0, 0.5]")
      ->capture_default_str();
  add_readout_options(*cmd, o->readout);
  cmd->add_option("--integrator", o->integrator, integrators().help())
      ->check(CLI::IsMember(integrators().names()))
      ->capture_default_str();
  add_adaptive_options(*cmd, o->adaptive);
  cmd->add_option("--passes", o->passes,
                  "Compositing passes, comma-separated, written into each EXR beside the beauty "
                  "(docs/passes.md). " +
                      pass_kinds().help())
      ->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance,
                  "exact: absolute error allowed per pixel and moving part")
      ->check(number_in(1e-12, 1e-1))
      ->capture_default_str();
  cmd->add_option("--taa-blend", o->taa_blend,
                  "taa: the weight of each new frame in the history (docs/alternatives.md)")
      ->check(number_in(0.01, 1.0))
      ->capture_default_str();
  cmd->add_option("--filter", o->filter, "Spatial filter. " + filters().help())
      ->check(CLI::IsMember(filters().names()))
      ->capture_default_str();
  std::string radii;
  for (const FilterEntry& f : filters()) {
    radii += (radii.empty() ? "" : ", ") + f.name + " " + CLI::detail::to_string(f.default_radius);
  }
  cmd->add_option("--filter-radius", o->filter_radius,
                  "Filter radius in pixels, from " + CLI::detail::to_string(min_filter_radius) +
                      " to " + CLI::detail::to_string(max_filter_radius) + " (default: " + radii +
                      ")");
  cmd->add_option("--seed", o->seed, "Seed of every random choice")->check(whole_number_64());
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")
      ->check(whole_number(0, 1024));
  cmd->add_option("--embree-isa", o->embree_isa,
                  "The most Embree's kernels may use: frames are bit-identical for any thread "
                  "count, and on every machine too when this is pinned (e.g. avx2)")
      ->check(CLI::IsMember(embree_isa_names()))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress line");
  cmd->add_flag("--resume", o->resume,
                "Image sequences: skip the frames already complete, render the rest");
  cmd->add_option("--stats", o->stats, "Write per-frame statistics as JSON");
  add_video_options(*cmd, o->video);
  cmd->callback([&action, o] { action = [o] { run_render(*o); }; });
}

}  // namespace shutter
