// The wheel's exact coverage: disk–box areas for the hub and rim, clipped convex polygons for
// the spokes, each integrated over the exposure.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "objects/wheel.h"
#include "render/exact_frame.h"

namespace shutter {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;

// A spoke of the wheel on the film, its axis along (c, s) from the centre.
std::array<Point2, 4> spoke_on_film(const Wheel& w, double c, double s, const Camera& film,
                                    double time) {
  const double half = 0.5 * w.spoke_width;
  const double x0 = w.hub_radius, x1 = w.spoke_outer_x();
  auto at = [&](double x, double y) {
    return film.project({w.center_x + c * x - s * y, w.center_y + s * x + c * y, 0}, time);
  };
  return {at(x0, -half), at(x1, -half), at(x1, half), at(x0, half)};
}

// Into [-pi, pi]. fmod only for angles of more than a turn and a half: most offsets are
// within one, and one step either way then gives what fmod would, exactly.
double wrap_angle(double a) {
  if (std::abs(a) > 3 * std::numbers::pi) a = std::fmod(a, two_pi);
  if (a > std::numbers::pi) a -= two_pi;
  if (a < -std::numbers::pi) a += two_pi;
  return a;
}

// The spokes repeat every 1/spokes of a turn. Where one exposure spans whole such periods, at
// a constant speed through a uniform shutter seen by a still camera, every period adds the
// same area to a pixel: the exposure is `whole` periods of `length` (fractions of the
// exposure) and a remainder. Integrating one period and the remainder is exact at any speed,
// where panels over the whole exposure would need to be finer than a period, thousands of
// times over.
struct SpokePeriods {
  double whole, length;
};

std::optional<SpokePeriods> spoke_periods(const Wheel& w, const ExactFrame& f) {
  if (f.shutter.instantaneous() || !f.shutter.uniform() || f.camera_speed != 0 ||
      w.speed_start != w.speed_end) {
    return std::nullopt;
  }
  const double turned = std::abs(w.angle_at(f.close, f.duration) - w.angle_at(f.open, f.duration));
  const double period = two_pi / w.spokes;
  const double whole = std::floor(turned / period);
  if (whole < 1) return std::nullopt;
  return SpokePeriods{whole, period / turned};
}

class WheelCoverage final : public ExactCoverage {
 public:
  WheelCoverage(const Wheel& wheel, const ExactFrame& frame)
      : w_(wheel), f_(frame), periods_(spoke_periods(wheel, frame)) {
    for (int i = 0; i < wheel.spokes; ++i) {
      const double a = two_pi * i / wheel.spokes;
      spoke_turns_.push_back({std::cos(a), std::sin(a)});
    }
  }

  void add(const FilmPixel& pixel, ExactValue& value) const override {
    add_hub_and_rim(pixel, value);
    add_spokes(pixel, value);
  }

 private:
  // Hub and rim look the same however the wheel turns; only a moving camera moves them.
  void add_hub_and_rim(const FilmPixel& pixel, ExactValue& value) const {
    auto circles = [&](double t) {
      const Point2 c = f_.film.project({w_.center_x, w_.center_y, 0}, t);
      const double s = f_.film.pixels_per_unit();
      return std::array<double, 3>{disk_box_area(c.x, c.y, w_.hub_radius * s, pixel.box),
                                   disk_box_area(c.x, c.y, w_.radius * s, pixel.box),
                                   disk_box_area(c.x, c.y, w_.rim_inner_radius() * s, pixel.box)};
    };
    if (f_.camera_speed == 0) {
      const auto a = circles(f_.open);
      f_.add(value, "hub", w_.hub_color, a[0] / pixel.area);
      f_.add(value, "rim", w_.rim_color, (a[1] - a[2]) / pixel.area);
      return;
    }
    const double motion = f_.camera_speed * f_.span() * f_.film.pixels_per_unit();
    auto hub = [&](double t) { return circles(t)[0]; };
    auto rim = [&](double t) {
      const auto a = circles(t);
      return a[1] - a[2];
    };
    f_.add(value, "hub", w_.hub_color,
           f_.over_shutter(hub, pixel.delay, motion, f_.tolerance) / pixel.area);
    f_.add(value, "rim", w_.rim_color,
           f_.over_shutter(rim, pixel.delay, motion, f_.tolerance) / pixel.area);
  }

  // Which spokes can reach a pixel while any line is exposed: those whose angle, seen from the
  // wheel centre, comes within `window` of the pixel's, and how far they move across it during
  // one line's exposure.
  struct SpokeReach {
    double pixel_angle, window;
    double crossings;  // for ExactFrame::over_shutter
  };
  std::optional<SpokeReach> spoke_reach(const FilmPixel& pixel) const {
    const Point2 centre = f_.film.project({w_.center_x, w_.center_y, 0}, f_.open);
    const double s = f_.film.pixels_per_unit();
    const double camera_motion = f_.camera_speed * f_.span() * s;
    const double camera_sweep = f_.camera_speed * (f_.last_close() - f_.open) * s;
    const double dx = pixel.x + 0.5 - centre.x, dy = centre.y - (pixel.y + 0.5);  // y up
    const double rho = std::hypot(dx, dy), reach = f_.radius * std::numbers::sqrt2 + camera_sweep;
    // A spoke's farthest points are its outer corners, on the rim's inner circle: for a wide
    // spoke well beyond spoke_outer_x, its distance along the axis.
    if (rho - reach > w_.rim_inner_radius() * s || rho + reach < w_.hub_radius * s) {
      return std::nullopt;
    }
    const double nearest = std::max(rho - reach, 0.5 * w_.spoke_width * s);
    const double window =
        (rho <= reach ? std::numbers::pi : std::asin(std::min(1.0, reach / rho))) +
        std::asin(std::min(1.0, 0.5 * w_.spoke_width * s / nearest));
    const double fastest = std::max(std::abs(w_.angular_speed_at(f_.open, f_.duration)),
                                    std::abs(w_.angular_speed_at(f_.last_close(), f_.duration)));
    const double motion = fastest * f_.span() * (rho + reach) + camera_motion;
    const double feature = std::min(1.0, w_.spoke_width * s);
    return SpokeReach{std::atan2(dy, dx), window, motion / feature};
  }

  void add_spokes(const FilmPixel& pixel, ExactValue& value) const {
    const auto r = spoke_reach(pixel);
    if (!r) return;
    auto spokes = [&](double t) {
      return spoke_area(pixel.box, w_.angle_at(t, f_.duration), r->pixel_angle, r->window, t);
    };
    double area = 0;
    if (f_.shutter.instantaneous()) {
      area = spokes(f_.open + pixel.delay);
    } else {
      // Outside the windows the area is exactly 0: the tolerance is the windows', each to the
      // share its length is of theirs.
      auto over = [&](double from, double to, double tolerance) {
        double windows = 0, sum = 0;
        for_each_spoke_window(*r, pixel.delay, from, to,
                              [&](double a, double b) { windows += b - a; });
        for_each_spoke_window(*r, pixel.delay, from, to, [&](double a, double b) {
          sum += f_.over_part_of_shutter(spokes, pixel.delay, a, b, r->crossings,
                                         tolerance * (b - a) / windows);
        });
        return sum;
      };
      area = periods_ ? over_periods(over) : over(0, 1, f_.tolerance);
    }
    f_.add(value, "spokes", w_.spoke_color, area / pixel.area);
  }

  // Calls fn(a, b), in order, for each part [a, b] of [from, to] (fractions of the exposure)
  // during which some spoke is within the reach's window of the pixel's angle: outside them
  // no spoke touches the pixel and the area is 0, so the panels, a quarter of a crossing each,
  // go only where a spoke passes. The angle is quadratic in time; it stays within
  // |acceleration|·Δt²/8 of its chord across the interval, by which the window widens so that
  // the chord's windows hold the true ones. A moving camera moves the pixel's angle too: no
  // windows then.
  template <class Fn>
  void for_each_spoke_window(const SpokeReach& r, double delay, double from, double to,
                             Fn&& fn) const {
    if (to <= from) return;
    const double t0 = f_.open + delay + from * f_.span(), t1 = f_.open + delay + to * f_.span();
    const double acceleration = two_pi * (w_.speed_end - w_.speed_start) / f_.duration;
    const double window = r.window + std::abs(acceleration) * (t1 - t0) * (t1 - t0) / 8;
    const double spacing = two_pi / w_.spokes;
    // The pixel's angle less the chord's: g(s) = g0 - turn·s over s in [0, 1]; spoke windows
    // are where g is within `window` of a multiple of the spacing.
    const double g0 = r.pixel_angle - w_.angle_at(t0, f_.duration);
    const double turn = w_.angle_at(t1, f_.duration) - w_.angle_at(t0, f_.duration);
    if (f_.camera_speed != 0 || 2 * window >= spacing || turn == 0) {
      fn(from, to);
      return;
    }
    const double g1 = g0 - turn;
    const double first = std::ceil((std::min(g0, g1) - window) / spacing);
    const double last = std::floor((std::max(g0, g1) + window) / spacing);
    const double length = to - from;
    // In the order s rises: g falls when the wheel turns forward, so multiples from the top.
    for (double i = 0; i <= last - first; ++i) {
      const double k = turn > 0 ? last - i : first + i;
      const double s0 =
          std::clamp((g0 - (k * spacing + (turn > 0 ? window : -window))) / turn, 0.0, 1.0);
      const double s1 =
          std::clamp((g0 - (k * spacing - (turn > 0 ? window : -window))) / turn, 0.0, 1.0);
      if (s1 > s0) fn(from + s0 * length, i == last - first && s1 == 1.0 ? to : from + s1 * length);
    }
  }

  // An exposure of K whole periods and a remainder r: K + 1 copies of [0, r] and K of
  // [r, period], each integrated once.
  struct PeriodSpan {
    double from, to, copies;
  };
  std::array<PeriodSpan, 2> period_spans() const {
    const double k = periods_->whole, period = periods_->length;
    const double r = std::max(0.0, 1 - k * period);
    return {{{0, r, k + 1}, {r, period, k}}};
  }
  // Each span to its share of the tolerance.
  template <class Over>
  double over_periods(const Over& over) const {
    double area = 0;
    for (const PeriodSpan& span : period_spans()) {
      area += span.copies * over(span.from, span.to, f_.tolerance / (2 * span.copies));
    }
    return area;
  }

  FilmFootprint footprint() const override {
    const Point2 a = f_.film.project({w_.center_x, w_.center_y, 0}, f_.open);
    const Point2 b = f_.film.project({w_.center_x, w_.center_y, 0}, f_.last_close());
    const Box2 path{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
    return {{.box = path, .radius = w_.radius * f_.film.pixels_per_unit()}};
  }

  double work(const FilmPixel& pixel) const override {
    const auto r = spoke_reach(pixel);
    if (!r) return 0;
    const double in_window =
        r->window >= std::numbers::pi
            ? w_.spokes
            : std::min<double>(w_.spokes, r->window * w_.spokes / std::numbers::pi + 1);
    if (f_.shutter.instantaneous()) return in_window;
    double evaluations = 0;
    auto count = [&](double from, double to) {
      for_each_spoke_window(*r, pixel.delay, from, to, [&](double a, double b) {
        evaluations += f_.fewest_evaluations(r->crossings * (b - a));
      });
    };
    if (periods_) {
      for (const PeriodSpan& span : period_spans()) count(span.from, span.to);
    } else {
      count(0, 1);
    }
    return evaluations * in_window;
  }

  // The spokes' area inside the box with the wheel turned to `angle`: all of them when the
  // window is a half turn or more, else the spoke nearest the pixel's angle and its
  // neighbours while they are within the window.
  double spoke_area(const Box2& box, double angle, double pixel_angle, double window,
                    double t) const {
    // One cosine and sine a turn; each spoke's axis is the first's turned by its table entry.
    const double c = std::cos(angle), s = std::sin(angle);
    auto spoke = [&](int i) {
      const Point2 turn = spoke_turns_[static_cast<std::size_t>(i)];
      return convex_polygon_box_area(
          spoke_on_film(w_, c * turn.x - s * turn.y, s * turn.x + c * turn.y, f_.film, t), box);
    };
    double area = 0;
    if (window >= std::numbers::pi) {
      for (int i = 0; i < w_.spokes; ++i) area += spoke(i);
      return area;
    }
    const double spacing = two_pi / w_.spokes;
    const double offset = wrap_angle(pixel_angle - angle);
    const int nearest_spoke = static_cast<int>(std::lround(offset / spacing));
    for (int step = 0; 2 * step <= w_.spokes; ++step) {
      bool any = false;
      for (int sign : {1, -1}) {
        // Each spoke once: step 0, and the one opposite when the count is even.
        if (sign < 0 && (step == 0 || 2 * step == w_.spokes)) continue;
        const int i = nearest_spoke + sign * step;
        if (std::abs(wrap_angle(offset - i * spacing)) > window) continue;
        any = true;
        area += spoke(((i % w_.spokes) + w_.spokes) % w_.spokes);
      }
      if (!any && step > 0) break;
    }
    return area;
  }

  const Wheel& w_;
  const ExactFrame& f_;
  std::optional<SpokePeriods> periods_;
  std::vector<Point2> spoke_turns_;  // cosine and sine of each spoke's angle from the first
};

}  // namespace

std::unique_ptr<ExactCoverage> Wheel::exact(const ExactFrame& frame) const {
  return std::make_unique<WheelCoverage>(*this, frame);
}

}  // namespace shutter
