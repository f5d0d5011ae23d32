#pragma once

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "core/color.h"
#include "core/vec3.h"

namespace shutter {

// Looks along -z at the plane z = 0; the image centre sees `center`, and the image spans
// `height` world units vertically (its width follows from the aspect ratio).
struct OrthographicProjection {
  double center_x = 0, center_y = 0;
  double height = 2.0;
};

struct PinholeProjection {
  Vec3 position{0, 0, 5};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_degrees = 45;  // vertical field of view
};

struct CameraDesc {
  std::variant<OrthographicProjection, PinholeProjection> projection;
  int width = 640;
  int height = 360;
  Vec3 velocity{};  // world units per second; a moving camera translates its rays
};

struct AnimationDesc {
  double fps = 24;
  int frames = 24;
  double shutter_angle = 0;  // degrees, the default the CLI can override
};

// A wheel in the plane z = 0 made of parts that never overlap, so its coverage of any region is
// a sum of areas: a hub disk, spokes, and a rim annulus. A spoke is the rectangle of width
// spoke_width from the hub circle outwards, cut short where its outer corners touch the rim's
// inner circle: it touches both and overlaps neither.
struct WheelDesc {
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
  // linearly to speed_end at t = duration (equal for a constant speed).
  double speed_start = 0, speed_end = 0;
  double duration = 1;  // seconds over which the ramp runs: the animation's length
  double phase_degrees = 0;

  double rim_inner_radius() const { return radius - rim_width; }
  // Where a spoke ends: its outer corners lie on the rim's inner circle.
  double spoke_outer_x() const;
  // Rotation angle in radians at time t (seconds), the integral of the speed ramp.
  double angle_at(double t) const;
  // Speed in revolutions per second at time t, and the same in radians per second.
  double speed_at(double t) const;
  double angular_speed_at(double t) const;
};

// Vertical rectangular pickets standing on a baseline, all in one plane, moving along it.
struct FenceDesc {
  int pickets = 40;
  double picket_width = 0.1;
  double spacing = 0.25;  // centre-to-centre distance along the fence
  double height = 1.0;
  Vec3 origin{0, 0, 0};     // bottom-left corner of the first picket
  Vec3 direction{1, 0, 0};  // along the fence, horizontal; normalised by the loader
  double velocity = 0;      // world units per second along direction
  Color color{0.9f, 0.9f, 0.9f};
};

// The plane y = elevation covered in square checks; bounded by `extent` (half-size in world
// units around the origin, 0 for the largest plane Embree handles well).
struct CheckerboardDesc {
  double check_size = 1.0;
  double elevation = 0;
  double extent = 0;
  std::array<Color, 2> colors{Color{0.05f, 0.05f, 0.05f}, Color{0.95f, 0.95f, 0.95f}};
};

struct Scene {
  std::string source;  // the file it came from, for messages
  CameraDesc camera;
  AnimationDesc animation;
  Color background{0.1f, 0.1f, 0.1f};
  std::vector<WheelDesc> wheels;
  std::vector<FenceDesc> fences;
  std::vector<CheckerboardDesc> checkerboards;

  double frame_duration() const { return 1.0 / animation.fps; }
};

}  // namespace shutter
