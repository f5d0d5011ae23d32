#pragma once

#include <cmath>
#include <optional>

#include "core/point2.h"
#include "core/vec3.h"
#include "scene/scene.h"

namespace shutter {

struct Ray {
  Vec3 origin;
  Vec3 direction;
};

// Maps film positions (pixels, y down, (0, 0) the top-left corner of the image) at a time to
// world rays, and world points back to the film: the sampled renderer, the exact reference and
// the analysers share this one mapping. The resolution may differ from the scene's: the
// vertical extent (orthographic height or pinhole field of view) is kept and the width follows
// the aspect ratio.
class Camera {
 public:
  Camera(const CameraDesc& desc, int width, int height);
  // Both projections are affine in the film position (the orthographic origin moves, the
  // pinhole direction turns) and the origin moves with the camera: one branch-free formula,
  // inline, because every sample of every integrator calls it.
  Ray ray(double film_x, double film_y, double time) const {
    return {
        origin_at_corner_ + origin_per_x_ * film_x + origin_per_y_ * film_y + ray_velocity_ * time,
        direction_at_corner_ + direction_per_x_ * film_x + direction_per_y_ * film_y};
  }

  // Where the ray through film position `at` at `time` meets the plane through `point` with
  // normal `normal`; nullopt when it runs parallel to it or meets it behind the ray's start.
  // Inline, with film_shift(): each packet's motion query asks several times per object.
  std::optional<Vec3> on_plane(Point2 at, double time, const Vec3& point,
                               const Vec3& normal) const {
    const Ray r = ray(at.x, at.y, time);
    const double facing = dot(r.direction, normal);
    if (std::abs(facing) < 1e-12) return std::nullopt;
    const double along = dot(point - r.origin, normal) / facing;
    if (along < 0) return std::nullopt;
    return r.origin + r.direction * along;
  }
  // How far, in pixels, a world point moving from p0 at t0 to p1 at t1 shifts on the film;
  // nullopt for a pinhole camera when either end lies behind the pinhole.
  std::optional<Point2> film_shift(const Vec3& p0, double t0, const Vec3& p1, double t1) const {
    if (!orthographic_ && (depth(p0, t0) <= 0 || depth(p1, t1) <= 0)) return std::nullopt;
    const Point2 a = project(p0, t0), b = project(p1, t1);
    return Point2{b.x - a.x, b.y - a.y};
  }

  // When the sensor starts exposing film position (x, y): frame intervals after the first
  // line does, 0 everywhere for a global shutter. Inline and affine, like ray(): every sample
  // of a rolling-shutter render asks.
  double readout_delay(double x, double y) const {
    return delay_at_corner_ + delay_per_x_ * x + delay_per_y_ * y;
  }
  bool rolling() const { return delay_per_x_ != 0 || delay_per_y_ != 0; }
  // The last line's delay: how much later than the first line's the frame's exposure ends.
  double readout_skew() const { return desc_.readout.skew; }
  // Whether the delay changes down the film (rows share it) rather than across it (columns).
  bool readout_by_rows() const { return delay_per_y_ != 0; }

  bool orthographic() const { return orthographic_; }
  // How fast the image moves with the camera, in world units per second: the orthographic
  // camera's motion along its view axis changes nothing, and its rays ignore it.
  double image_speed() const { return length(ray_velocity_); }
  // Orthographic rays start at this z, in front of whatever lies below it.
  static constexpr double orthographic_start_z = 1e4;
  // Orthographic cameras: pixels per world unit.
  double pixels_per_unit() const { return pixels_per_unit_; }
  // Pinhole cameras: how far p lies in front of the pinhole, along the view axis, at `time`.
  // Inline, with project(): the exact integrator calls them in its innermost loop.
  double depth(const Vec3& p, double time) const {
    const auto& c = std::get<PinholeProjection>(desc_.projection);
    return dot(p - (c.position + desc_.velocity * time), forward_);
  }
  // How far p lies along the view at `time`, for ordering surfaces: the pinhole's depth();
  // for the orthographic camera, how far below where its rays start.
  double view_depth(const Vec3& p, double time) const {
    return orthographic_ ? orthographic_start_z - p.z : depth(p, time);
  }
  // Where world point p lands on the film at `time`: the inverse of ray(). The orthographic
  // camera ignores z; for the pinhole, p must lie in front (depth > 0).
  Point2 project(const Vec3& p, double time) const {
    const Vec3 shift = desc_.velocity * time;
    if (orthographic_) {
      const auto& o = std::get<OrthographicProjection>(desc_.projection);
      return {half_width_px_ + (p.x - shift.x - o.center_x) * pixels_per_unit_,
              half_height_px_ - (p.y - shift.y - o.center_y) * pixels_per_unit_};
    }
    // ray() leaves d = forward + right·sx + up·sy, with right and up scaled to the film.
    const auto& c = std::get<PinholeProjection>(desc_.projection);
    const Vec3 d = p - (c.position + shift);
    const double inverse_z = 1.0 / dot(d, forward_);
    const double sx = dot(d, right_) * inverse_z * inverse_right_squared_;
    const double sy = dot(d, up_) * inverse_z * inverse_up_squared_;
    return {half_width_px_ * (sx + 1.0), half_height_px_ * (1.0 - sy)};
  }

 private:
  CameraDesc desc_;
  bool orthographic_;
  Vec3 ray_velocity_;          // the camera's, less the orthographic camera's motion along z
  Vec3 right_, up_, forward_;  // pinhole basis, scaled to the film at unit distance
  // ray() at film position (0, 0), time 0, and its change per pixel along x and y.
  Vec3 origin_at_corner_, origin_per_x_, origin_per_y_;
  Vec3 direction_at_corner_, direction_per_x_, direction_per_y_;
  // For project(), which the exact integrator calls in its inner loop: half the film in
  // pixels, the orthographic pixels per world unit, and the pinhole basis' inverse squares.
  double half_width_px_, half_height_px_, pixels_per_unit_ = 0;
  double delay_at_corner_ = 0, delay_per_x_ = 0, delay_per_y_ = 0;  // readout_delay()
  double inverse_right_squared_ = 0, inverse_up_squared_ = 0;
};

}  // namespace shutter
