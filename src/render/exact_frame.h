#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "core/color.h"
#include "filter/shutter.h"
#include "render/adaptive_simpson.h"
#include "render/exact_area.h"
#include "render/film_footprint.h"
#include "scene/camera.h"

namespace shutter {

// One pixel as the exact integrator sees it: its index and its box-filter square on the film,
// or a part of that square. Under a rolling shutter the part is a strip along the readout's
// lines, whose exposure opens `delay` seconds after the first line's; 0 for a global shutter.
struct FilmPixel {
  int x, y;
  Box2 box;
  double area;
  double delay;
};

// What an object's coverage adds to a pixel: its colour less the background's, and, when the
// Cryptomatte pass asks, each part's fraction of the pixel.
struct PartFraction {
  std::string_view part;
  double fraction;
};
struct ExactValue {
  Color color{};
  std::vector<PartFraction>* parts = nullptr;
};

// One frame's exposure as the exact integrator sees it, and the two things every object's
// exact coverage does with it: integrate a coverage over the shutter, and add a part's
// coverage to a pixel.
struct ExactFrame {
  const Camera& film;
  const Shutter& shutter;
  double open, close;   // seconds: the first readout line's exposure, all of it for a global one
  double readout;       // seconds from the first line's opening to the last line's
  double duration;      // the animation's, over which speed ramps run
  double radius;        // of the box filter, in pixels
  double tolerance;     // absolute, per pixel and moving part
  double camera_speed;  // world units per second
  Color background;

  // How long one line is exposed.
  double span() const { return close - open; }
  // When the last line's exposure closes: the end of anything a coverage may sweep.
  double last_close() const { return close + readout; }

  // ∫ coverage(t) over the exposure of a pixel whose line opens `delay` after the first,
  // weighted by the shutter's shape. `crossings` is how far the part moves across the film
  // during the exposure, in units of the smaller of a pixel and the part's own width: the
  // scale of the kinks in coverage(t). Panels of a quarter of that: with half, five nodes
  // could straddle an edge's entry and fit a quadratic by chance.
  template <class Coverage>
  double over_shutter(Coverage&& coverage, double delay, double crossings,
                      double part_tolerance) const {
    if (shutter.instantaneous()) return coverage(open + delay);
    return over_part_of_shutter(coverage, delay, 0.0, 1.0, crossings, part_tolerance);
  }
  // The same over [from, to] of the open interval (fractions of it); `crossings` is still the
  // whole exposure's.
  template <class Coverage>
  double over_part_of_shutter(Coverage&& coverage, double delay, double from, double to,
                              double crossings, double part_tolerance) const {
    const double start = open + delay;
    return integrate_adaptive(
        [&](double x) {
          const double d = shutter.density(x);
          return d > 0 ? d * coverage(start + x * span()) : 0.0;
        },
        from, to, part_tolerance, panels(crossings * (to - from)));
  }

  // Capped only so that the count fits an int: a frame that would need anywhere near as many
  // is refused first by its work (ExactCoverage::work).
  int panels(double crossings) const {
    return static_cast<int>(std::clamp(std::ceil(4 * crossings), 2.0, 1e9));
  }
  // The fewest times over_shutter() asks for the coverage: two nodes a panel and the start.
  double fewest_evaluations(double crossings) const {
    return shutter.instantaneous() ? 1.0 : 1.0 + 2.0 * panels(crossings);
  }

  // A part of `color` covering `fraction` of a pixel replaces that much of the background.
  // `part` is the part's name within its object ("spokes"; "" for an object of one part).
  void add(ExactValue& value, std::string_view part, Color color, double fraction) const {
    value.color += (color - background) * static_cast<float>(fraction);
    if (value.parts) value.parts->push_back({part, fraction});
  }
};

// An object's exact coverage of the film during one frame's exposure: what it adds to each
// pixel, part by part. Made once per frame (what it precomputes is shared by every pixel)
// and then asked from many threads at once.
class ExactCoverage {
 public:
  virtual ~ExactCoverage() = default;
  virtual void add(const FilmPixel& pixel, ExactValue& value) const = 0;
  // At least how many polygon or disk areas add() computes for the pixel, from the same
  // reach and motion it integrates with, for the exact integrator to refuse a frame that
  // would take hours. Kinds whose cost cannot run away leave it 0.
  virtual double work(const FilmPixel& /*pixel*/) const { return 0; }
  // Where on the film add() can add anything during the exposure. Coverages add, which is
  // right only where no two objects cover the same point at once: the exact integrator
  // refuses a frame whose objects' footprints meet.
  virtual FilmFootprint footprint() const = 0;
};

}  // namespace shutter
