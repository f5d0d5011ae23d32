#include "analysis/blade_analyser.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/wheel_analyser.h"
#include "core/error.h"
#include "core/luminance.h"
#include "filter/shutter.h"
#include "objects/wheel.h"
#include "scene/camera.h"

namespace shutter {

namespace {

// Where the film image of the world segment from a to b at time t crosses film row y, and at
// which fraction of the way from a to b; nullopt if it does not.
struct RowCrossing {
  double x, along;
};
std::optional<RowCrossing> cross_row(const Camera& film, Vec3 a, Vec3 b, double t, double y) {
  const Point2 p = film.project(a, t), q = film.project(b, t);
  if ((p.y - y) * (q.y - y) > 0 || p.y == q.y) return std::nullopt;
  const double s = (y - p.y) / (q.y - p.y);
  return RowCrossing{p.x + s * (q.x - p.x), s};
}

// The row's blade coverage, 0 (background) to 1 (blade), from luminance.
std::vector<double> row_coverage(const Image& frame, int row, double background, double blade) {
  std::vector<double> c(static_cast<std::size_t>(frame.width()));
  for (int x = 0; x < frame.width(); ++x) {
    c[x] = std::clamp((luminance(frame.at(x, row)) - background) / (blade - background), 0.0, 1.0);
  }
  return c;
}

// The coverage centroid of the run of covered pixels holding x (pixels whose coverage is over
// a fiftieth), or nullopt where x falls on no run.
std::optional<double> run_centroid(const std::vector<double>& c, double x) {
  constexpr double covered = 0.02;
  const int width = static_cast<int>(c.size());
  const int at = static_cast<int>(std::floor(x));
  if (at < 0 || at >= width || c[at] <= covered) return std::nullopt;
  int lo = at, hi = at;
  while (lo > 0 && c[lo - 1] > covered) --lo;
  while (hi + 1 < width && c[hi + 1] > covered) ++hi;
  if (lo == 0 || hi == width - 1) return std::nullopt;  // cut by the frame's edge
  double sum = 0, moment = 0;
  for (int i = lo; i <= hi; ++i) {
    sum += c[i];
    moment += (i + 0.5) * c[i];
  }
  return moment / sum;
}

// The wheel's blades as one frame's rows see them: each row at its own instant.
class RowBlades {
 public:
  RowBlades(const Scene& scene, const Wheel& wheel, const Camera& film, const Shutter& shutter,
            std::int64_t number)
      : scene_(scene), w_(wheel), film_(film), shutter_(shutter), number_(number) {}

  // The middle of the exposure of film row y (continuous).
  double time_of(double y) const {
    return (static_cast<double>(number_) + shutter_.open() + film_.readout_delay(0, y) +
            0.5 * (shutter_.close() - shutter_.open())) *
           scene_.frame_duration();
  }
  // Where the line along blade k, `offset` across it (±half its width: its edges), crosses
  // film row y at the row's instant.
  std::optional<RowCrossing> line(int k, double offset, double y) const {
    const double t = time_of(y);
    const double a = w_.angle_at(t, scene_.duration()) + 2 * std::numbers::pi * k / w_.spokes;
    const Vec3 u{std::cos(a), std::sin(a), 0}, n{-u.y, u.x, 0};
    const Vec3 c = Vec3{w_.center_x, w_.center_y, 0} + n * offset;
    return cross_row(film_, c + u * w_.hub_radius, c + u * w_.spoke_outer_x(), t, y);
  }
  // The centroid of blade k's chords over pixel row `row`'s height, as its coverage centroid
  // takes it: the chord's middle (the centre line's crossing) weighted by the chord's length.
  // Where a blade runs nearly along the rows, both change within one row.
  std::optional<double> centre_over_row(int k, int row) const {
    constexpr int steps = 8;
    const double half = 0.5 * w_.spoke_width;
    double moment = 0, length = 0;
    for (int i = 0; i < steps; ++i) {
      const double y = row + (i + 0.5) / steps;
      const auto a = line(k, half, y), b = line(k, -half, y);
      if (!a || !b) return std::nullopt;
      moment += 0.5 * (a->x + b->x) * std::abs(b->x - a->x);
      length += std::abs(b->x - a->x);
    }
    return moment / length;
  }

 private:
  const Scene& scene_;
  const Wheel& w_;
  const Camera& film_;
  const Shutter& shutter_;
  std::int64_t number_;
};

// Where blade k crosses a row, and whether cleanly: its two edges both cross between the
// hub and the tip, a pixel clear of each, its chord lies two pixels clear of the hub disk and
// is at most four widths long.
struct Chord {
  int blade;
  double lo, hi;
  std::optional<double> centre;  // set when clean
};
std::optional<Chord> chord_of(const RowBlades& blades, const Wheel& w, const Camera& film, int k,
                              int row) {
  const double y = row + 0.5, half = 0.5 * w.spoke_width, scale = film.pixels_per_unit();
  const auto left = blades.line(k, half, y), right = blades.line(k, -half, y);
  if (!left && !right) return std::nullopt;
  Chord chord{k, std::min(left ? left->x : 1e300, right ? right->x : 1e300),
              std::max(left ? left->x : -1e300, right ? right->x : -1e300), std::nullopt};
  const double margin = 1 / (scale * (w.spoke_outer_x() - w.hub_radius));
  const bool inside = left && right && std::min(left->along, right->along) > margin &&
                      std::max(left->along, right->along) < 1 - margin;
  const Point2 c = film.project({w.center_x, w.center_y, 0}, blades.time_of(y));
  const double hub = w.hub_radius * scale + 2;
  const bool clear_of_hub =
      std::hypot(chord.lo - c.x, y - c.y) > hub && std::hypot(chord.hi - c.x, y - c.y) > hub;
  if (inside && clear_of_hub && chord.hi - chord.lo < 4 * w.spoke_width * scale) {
    chord.centre = blades.centre_over_row(k, row);
  }
  return chord;
}

}  // namespace

BladeAnalysis analyse_blades(const Image& frame, std::int64_t number, const Scene& scene,
                             std::size_t index, const Shutter& shutter) {
  const Wheel& w = analysed_wheel(scene, index);
  const Camera film(scene.camera, frame.width(), frame.height());
  if (film.rolling() && !film.readout_by_rows()) {
    throw InputError(scene.source +
                     ": analyze propeller measures rows, each exposed at one "
                     "instant; a column readout varies along them");
  }
  const double background = luminance(scene.background), blade = luminance(w.spoke_color);
  if (std::abs(blade - background) < 0.02) {
    throw InputError(scene.source + ": the blades' colour is too near the background's to find");
  }
  const RowBlades blades(scene, w, film, shutter, number);
  BladeAnalysis out;
  double squares = 0;
  for (int row = 0; row < frame.height(); ++row) {
    std::vector<Chord> chords;
    for (int k = 0; k < w.spokes; ++k) {
      if (auto chord = chord_of(blades, w, film, k, row)) chords.push_back(*chord);
    }
    const std::vector<double> coverage = row_coverage(frame, row, background, blade);
    for (const Chord& chord : chords) {
      const bool apart = std::ranges::none_of(chords, [&](const Chord& other) {
        return other.blade != chord.blade && other.hi + 2 > chord.lo && other.lo - 2 < chord.hi;
      });
      if (!chord.centre || !apart) continue;
      const auto measured = run_centroid(coverage, *chord.centre);
      if (!measured) continue;
      const double deviation = std::abs(*measured - *chord.centre);
      out.crossings.push_back({row, chord.blade, *chord.centre, *measured});
      squares += deviation * deviation;
      out.max_deviation = std::max(out.max_deviation, deviation);
    }
  }
  if (!out.crossings.empty()) {
    out.rms_deviation = std::sqrt(squares / static_cast<double>(out.crossings.size()));
  }
  return out;
}

}  // namespace shutter
