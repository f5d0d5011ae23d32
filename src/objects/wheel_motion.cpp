// How far the wheel's parts move across the film near a film point during one exposure: the
// hub and rim only as the camera moves them, the spokes also along their circle.
#include <cmath>
#include <numbers>

#include "objects/wheel.h"
#include "scene/camera.h"

namespace shutter {

std::optional<FilmMotion> Wheel::film_motion(const Camera& film, Point2 at, double reach,
                                             double open, double close, double duration) const {
  // An orthographic film scales the wheel's plane alike in every direction, so the test below
  // that no part of it is within reach is the film distance from its centre against its radius
  // in pixels and the reach: asked first, with a margin far beyond both tests' rounding, it
  // spares most of a frame's packets the ray and the projections.
  if (film.orthographic()) {
    const Point2 centre = film.project({center_x, center_y, 0}, open);
    const double dx = at.x - centre.x, dy = at.y - centre.y;
    const double beyond = radius * film.pixels_per_unit() + reach;
    if (dx * dx + dy * dy > beyond * beyond * (1 + 1e-9)) return std::nullopt;
  }
  const auto p = film.on_plane(at, open, {center_x, center_y, 0}, {0, 0, 1});
  if (!p) return std::nullopt;
  const double dx = p->x - center_x, dy = p->y - center_y, rho = length(Point2{dx, dy});
  // Pixels per world unit here, along the circle: the film length of a short step along it.
  constexpr double step = 1e-3;
  const Vec3 tangent = rho > 0 ? Vec3{-dy / rho, dx / rho, 0} : Vec3{1, 0, 0};
  const auto along = film.film_shift(*p, open, *p + tangent * step, open);
  if (!along || (along->x == 0 && along->y == 0)) return std::nullopt;
  const double r = reach * step / length(*along);
  if (rho > radius + r) return std::nullopt;
  const auto camera = film.film_shift(*p, open, *p, close);
  if (!camera) return std::nullopt;
  const FilmMotion still = film_motion_of(*camera);
  const bool near_spokes = rho + r > hub_radius && rho - r < rim_inner_radius();
  const bool still_parts = rho - r < hub_radius || rho + r > rim_inner_radius();
  if (!near_spokes) return still;
  // The arc a spoke point sweeps, laid along the circle's tangent, after the camera's shift:
  // through a turn or more the chord would say nothing about how far the spokes sweep.
  const double arc = std::abs(angle_at(close, duration) - angle_at(open, duration)) * rho;
  const auto spun = film.film_shift(*p, open, *p + tangent * arc, close);
  if (!spun) return std::nullopt;
  FilmMotion moving = film_motion_of(*spun);
  // The spokes across their motion: each as wide as it is, one every 1/spokes of the circle.
  const double pixels_per_unit = length(*along) / step;
  moving.bar_width = spoke_width * pixels_per_unit;
  moving.bar_period = 2 * std::numbers::pi * rho / spokes * pixels_per_unit;
  if (!still_parts) return moving;
  if (still.fastest > moving.fastest) return FilmMotion{moving.fastest, still.fastest, still.shift};
  moving.slowest = still.fastest;
  return moving;
}

}  // namespace shutter
