#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "analysis/power_spectrum.h"
#include "app/commands.h"
#include "app/number_list.h"
#include "app/option_checks.h"
#include "app/pattern_options.h"
#include "core/error.h"
#include "core/file_extension.h"
#include "core/hash.h"
#include "io/image_file.h"
#include "io/output_check.h"
#include "io/text_overlay.h"
#include "io/whole_file.h"

namespace shutter {

namespace {

struct SamplesOptions {
  PatternSpec pattern;
  std::size_t n = 256;
  std::uint64_t seed = 0;
  std::string pixel = "0,0";
  bool raw = false;
  std::string output;
};

constexpr int spectrum_radius = 63;
constexpr int panel = (2 * spectrum_radius + 1) * 4;  // four pixels per frequency
constexpr int margin = 24;
constexpr int spectrum_sets = 32;
// The spectrum costs sets·n·(2r+1)² products. Beyond this n a pattern's characteristic ring
// (near frequency sqrt(n)) lies outside the picture, which then shows only the dark centre
// that any smaller n shows too, so the spectrum is of this many points.
constexpr std::size_t spectrum_max_points = 4096;

void dot(Image& image, double cx, double cy) {
  for (int y = static_cast<int>(cy) - 2; y <= static_cast<int>(cy) + 2; ++y) {
    for (int x = static_cast<int>(cx) - 2; x <= static_cast<int>(cx) + 2; ++x) {
      if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) continue;
      if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= 1.8) image.at(x, y) = {0, 0, 0};
    }
  }
}

void frame_panel(Image& image, int x0, int y0, Color fill) {
  for (int y = y0; y < y0 + panel; ++y) {
    for (int x = x0; x < x0 + panel; ++x) image.at(x, y) = fill;
  }
}

// A projection of the points onto two of their axes, y up.
void draw_points(Image& image, int x0, int y0, const std::vector<SamplePoint>& points,
                 bool time_axis) {
  frame_panel(image, x0, y0, {1, 1, 1});
  for (const SamplePoint& p : points) {
    const double v = time_axis ? p.t : p.y;
    dot(image, x0 + p.x * panel, y0 + (1.0 - v) * panel);
  }
}

// log10 of the spectrum, white-noise level (1) at mid grey, the DC term left black.
void draw_spectrum(Image& image, int x0, int y0, const PowerSpectrum& s) {
  frame_panel(image, x0, y0, {0, 0, 0});
  const int side = 2 * s.radius + 1, cell = panel / side;
  for (int fy = -s.radius; fy <= s.radius; ++fy) {
    for (int fx = -s.radius; fx <= s.radius; ++fx) {
      if (fx == 0 && fy == 0) continue;
      const double level = std::clamp(0.5 + 0.25 * std::log10(s.at(fx, fy) + 1e-9), 0.0, 1.0);
      const auto grey = static_cast<float>(level * level);  // roughly perceptual once sRGB-encoded
      for (int y = 0; y < cell; ++y) {
        for (int x = 0; x < cell; ++x) {
          image.at(x0 + (fx + s.radius) * cell + x, y0 + (s.radius - fy) * cell + y) = {grey, grey,
                                                                                        grey};
        }
      }
    }
  }
}

void run_samples(const SamplesOptions& o) {
  check_can_write("-o", o.output);
  int px = 0, py = 0;
  parse_numbers("--pixel", o.pixel, &px, &py);
  PatternSpec spec = o.pattern;
  spec.randomized = !o.raw;
  const auto pattern = make_pattern(spec);
  check_point_count(*pattern, o.n, "--n");
  std::vector<SamplePoint> points(o.n);
  const std::size_t placed = pattern->generate(pixel_key(o.seed, 0, px, py), points);
  points.resize(placed);
  if (placed < o.n) {
    std::fprintf(stderr, "shutter: %s placed %zu of %zu points\n", pattern->name().c_str(), placed,
                 o.n);
  }
  const std::string ext = lowercase_extension(o.output);
  const bool three = pattern->dimensions() == 3;
  if (ext == ".csv") {
    std::ostringstream csv;
    csv.precision(17);
    csv << (three ? "x,y,t\n" : "x,y\n");
    for (const SamplePoint& p : points) {
      csv << p.x << "," << p.y;
      if (three) csv << "," << p.t;
      csv << "\n";
    }
    write_whole_file(o.output, csv.str());
    return;
  }
  if (ext != ".png" && ext != ".exr") throw InputError(o.output + ": write .csv or .png");
  const int panels = three ? 3 : 2;
  Image image(panels * (panel + margin) + margin, panel + 3 * margin);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) image.at(x, y) = {0.85f, 0.85f, 0.85f};
  }
  const int top = 2 * margin;
  draw_points(image, margin, top, points, false);
  draw_text(image, margin, 4, pattern->name() + ", n = " + std::to_string(placed) + ": x-y", 16,
            {0, 0, 0});
  if (three) {
    draw_points(image, 2 * margin + panel, top, points, true);
    draw_text(image, 2 * margin + panel, 4, "x-t", 16, {0, 0, 0});
  }
  const int sx = margin + (panels - 1) * (panel + margin);
  const std::size_t spectrum_n = std::min(o.n, spectrum_max_points);
  draw_spectrum(image, sx, top,
                power_spectrum(*pattern, spectrum_n, spectrum_radius, spectrum_sets, o.seed));
  draw_text(image, sx, 4,
            "power spectrum of x-y, mean of " + std::to_string(spectrum_sets) + " pixels" +
                (spectrum_n < o.n ? " of n = " + std::to_string(spectrum_n) : ""),
            16, {0, 0, 0});
  write_image(o.output, image);
}

}  // namespace

void add_samples_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<SamplesOptions>();
  CLI::App* cmd = app.add_subcommand("samples", "Write or picture one pixel's sample points");
  add_pattern_options(*cmd, o->pattern);
  cmd->add_option("--n", o->n, "Number of points")->check(whole_number(1, 1 << 20));
  cmd->add_option("--dims", o->pattern.dims, "2 (x, y) or 3 (x, y, t)")
      ->check(CLI::IsMember({2, 3}));
  cmd->add_option("--seed", o->seed, "Seed")->check(whole_number_64());
  cmd->add_option("--pixel", o->pixel, "Pixel X,Y whose points to show");
  cmd->add_flag("--raw", o->raw, "The construction without per-pixel randomisation");
  cmd->add_option("-o,--output", o->output, "points.csv, or picture.png")->required();
  cmd->callback([&action, o] { action = [o] { run_samples(*o); }; });
}

}  // namespace shutter
