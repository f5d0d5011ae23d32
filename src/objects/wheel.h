#pragma once

#include "core/color.h"
#include "scene/scene_object.h"

namespace shutter {

class TomlReader;

// A wheel in the plane z = 0 made of parts that never overlap, so its coverage of any region is
// a sum of areas: a hub disk, spokes, and a rim annulus. A spoke is the rectangle of width
// spoke_width from the hub circle outwards, cut short where its outer corners touch the rim's
// inner circle: it touches both and overlaps neither. It turns by instance motion blur.
struct Wheel final : SceneObject {
  double center_x = 0, center_y = 0;
  double radius = 1.0;  // outer radius of the rim
  double rim_width = 0.08;
  double hub_radius = 0.15;
  int spokes = 8;
  double spoke_width = 0.05;
  Color rim_color{0.9f, 0.9f, 0.9f};
  Color spoke_color{0.9f, 0.9f, 0.9f};
  Color hub_color{0.9f, 0.9f, 0.9f};
  // Rotation in revolutions per second, counter-clockwise: speed_start at t = 0 ramping
  // linearly to speed_end at the end of the animation (equal for a constant speed).
  double speed_start = 0, speed_end = 0;
  double phase_degrees = 0;

  // A [[wheel]] table of a scene file; the errors name the file, line and key.
  static Wheel read(TomlReader& table);

  double rim_inner_radius() const { return radius - rim_width; }
  // Where a spoke ends along its axis: its outer corners lie on the rim's inner circle.
  double spoke_outer_x() const;
  // Rotation angle in radians at time t (seconds) of an animation `duration` seconds long: the
  // integral of the speed ramp.
  double angle_at(double t, double duration) const;
  // Speed in revolutions per second at time t, and the same in radians per second.
  double speed_at(double t, double duration) const;
  double angular_speed_at(double t, double duration) const;
  // The motion steps Embree interpolates over the exposure [open, close] (seconds): enough
  // that slerp between them follows the ramp (module-level bounds in wheel.cpp).
  int motion_steps(double open, double close, double duration) const;

  std::unique_ptr<SceneObject> clone() const override { return std::make_unique<Wheel>(*this); }
  std::string_view kind() const override { return "wheel"; }
  std::unique_ptr<ObjectGeometry> build(GeometryBuilder& builder,
                                        const std::string& label) const override;
  std::optional<FilmMotion> film_motion(const Camera& film, Point2 at, double reach, double open,
                                        double close, double duration) const override;
  std::string exact_unsupported(const CameraDesc& camera) const override;
  std::unique_ptr<ExactCoverage> exact(const ExactFrame& frame) const override;
};

}  // namespace shutter
