#include "objects/wheel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "render/exact_frame.h"
#include "render/frame_scene.h"
#include "render/scene_geometry.h"
#include "scene/scene_limits.h"
#include "scene/toml_reader.h"

namespace shutter {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;
constexpr double max_speed = 1000;  // revolutions per second
// Circles are polygons of this many sides: the radial error r·(1 − cos(π/n)) is under 5e-6 of
// the radius, far below a pixel at any resolution shutter allows.
constexpr int circle_segments = 1024;
// Slerp between two quaternion steps rotates at constant speed, which is exact for a constant
// spin; under acceleration it deviates from the true angle by α·Δt²/8 per step. Steps are added
// until that is below this many radians, and never span more than a quarter turn (slerp takes
// the shortest arc, so a step of half a turn or more would spin backwards).
constexpr double max_angle_error = 1e-5;
constexpr double max_step_angle = 0.5 * std::numbers::pi;

// A turn by `angle` about the z axis, then a move to `centre`.
RTCQuaternionDecomposition rotation_about_z(double angle, const Vec3& centre) {
  RTCQuaternionDecomposition q;
  rtcInitQuaternionDecomposition(&q);
  rtcQuaternionDecompositionSetQuaternion(&q, static_cast<float>(std::cos(0.5 * angle)), 0.0f, 0.0f,
                                          static_cast<float>(std::sin(0.5 * angle)));
  rtcQuaternionDecompositionSetTranslation(
      &q, static_cast<float>(centre.x), static_cast<float>(centre.y), static_cast<float>(centre.z));
  return q;
}

// A point of the wheel turns about its centre by the angle the wheel turns between two times.
class WheelTurn final : public PartMotion {
 public:
  WheelTurn(const Wheel& wheel, double duration) : wheel_(wheel), duration_(duration) {}
  Vec3 moved(const Vec3& p, double from, double to) const override {
    const double a = wheel_.angle_at(to, duration_) - wheel_.angle_at(from, duration_);
    const double c = std::cos(a), s = std::sin(a);
    const double x = p.x - wheel_.center_x, y = p.y - wheel_.center_y;
    return {wheel_.center_x + c * x - s * y, wheel_.center_y + s * x + c * y, p.z};
  }

 private:
  const Wheel& wheel_;
  double duration_;
};

// The spokes' object-space scene, turned and placed by each frame's instance.
class WheelGeometry final : public ObjectGeometry {
 public:
  WheelGeometry(const Wheel& wheel, double duration, std::string label, RTCScene spokes,
                std::size_t part)
      : wheel_(wheel),
        duration_(duration),
        label_(std::move(label)),
        spokes_(spokes),
        part_(part) {}

  std::string motion_unsupported(double open, double close) const override {
    const int steps = wheel_.motion_steps(open, close, duration_);
    if (steps <= RTC_MAX_TIME_STEP_COUNT) return "";
    return label_ + " turns too fast for this shutter: it needs " + std::to_string(steps) +
           " motion steps per frame and Embree allows " + std::to_string(RTC_MAX_TIME_STEP_COUNT) +
           "; shorten the shutter or slow the wheel";
  }

  void add_motion(FrameScene& frame, double open, double close) const override {
    const SceneGeometry& geometry = frame.geometry();
    const int steps = wheel_.motion_steps(open, close, duration_);
    const Vec3 centre = Vec3{wheel_.center_x, wheel_.center_y, 0} - geometry.origin();
    RTCGeometry inst = rtcNewGeometry(geometry.device().get(), RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, spokes_);
    // The step count must be set before the per-step transforms.
    rtcSetGeometryTimeStepCount(inst, static_cast<unsigned>(steps));
    for (int s = 0; s < steps; ++s) {
      const double t = steps == 1 ? open : open + (close - open) * s / (steps - 1);
      const RTCQuaternionDecomposition q = rotation_about_z(wheel_.angle_at(t, duration_), centre);
      rtcSetGeometryTransformQuaternion(inst, static_cast<unsigned>(s), &q);
    }
    frame.attach(inst, part_);
  }

 private:
  const Wheel& wheel_;
  double duration_;  // the scene's, in seconds: a wheel's speed ramps over it
  std::string label_;
  RTCScene spokes_;
  std::size_t part_;
};

}  // namespace

Wheel Wheel::read(TomlReader& t) {
  Wheel w;
  auto center = t.pair("center", {0, 0}, -world_limit, world_limit);
  w.center_x = center[0];
  w.center_y = center[1];
  w.radius = t.number("radius", w.radius, 1e-6, world_limit);
  // 0 leaves the part out: a rimless wheel is a propeller, its spokes the blades.
  w.rim_width = t.number("rim_width", w.rim_width, 0, world_limit);
  if (w.rim_width >= w.radius) t.fail("rim_width", "must be less than radius");
  w.hub_radius = t.number("hub_radius", w.hub_radius, 0, world_limit);
  w.spokes = static_cast<int>(t.integer("spokes", w.spokes, 1, 1024));
  w.spoke_width = t.number("spoke_width", w.spoke_width, 1e-9, world_limit);
  if (w.spoke_width >= 2 * w.rim_inner_radius()) {
    t.fail("spoke_width", "must be less than the rim's inner diameter");
  }
  if (w.spoke_outer_x() <= w.hub_radius) {
    t.fail("hub_radius", "leaves no room for spokes between the hub and the rim");
  }
  // Neighbouring spokes meet first at the hub; keep them apart so no two parts overlap.
  const double smallest_hub = 0.5 * w.spoke_width / std::tan(std::numbers::pi / w.spokes);
  if (w.spokes >= 3 && w.hub_radius <= smallest_hub) {
    t.fail("spoke_width",
           "is too wide: neighbouring spokes would overlap at the hub (a hub_radius "
           "over " +
               std::to_string(smallest_hub) + " keeps them apart)");
  }
  w.rim_color = t.color("rim_color", w.rim_color);
  w.spoke_color = t.color("spoke_color", w.spoke_color);
  w.hub_color = t.color("hub_color", w.hub_color);
  if (t.has("speed") && t.has("speed_ramp")) {
    t.fail("speed_ramp", "give either speed or speed_ramp, not both");
  }
  const double speed = t.number("speed", 0, -max_speed, max_speed);
  auto ramp = t.pair("speed_ramp", {speed, speed}, -max_speed, max_speed);
  w.speed_start = ramp[0];
  w.speed_end = ramp[1];
  w.phase_degrees = t.number("phase", 0, -360, 360);
  t.finish();
  return w;
}

double Wheel::spoke_outer_x() const {
  const double r = rim_inner_radius();
  const double half = 0.5 * spoke_width;
  return std::sqrt(r * r - half * half);
}

double Wheel::angle_at(double t, double duration) const {
  const double acceleration = (speed_end - speed_start) / duration;
  const double revolutions = speed_start * t + 0.5 * acceleration * t * t;
  return phase_degrees * std::numbers::pi / 180.0 + 2.0 * std::numbers::pi * revolutions;
}

double Wheel::speed_at(double t, double duration) const {
  return speed_start + (speed_end - speed_start) * t / duration;
}

double Wheel::angular_speed_at(double t, double duration) const {
  return 2.0 * std::numbers::pi * speed_at(t, duration);
}

int Wheel::motion_steps(double open, double close, double duration) const {
  const double dt = close - open;
  if (dt <= 0) return 1;
  const double start = angular_speed_at(open, duration), end = angular_speed_at(close, duration);
  const double fastest = std::max(std::abs(start), std::abs(end));
  const double acceleration = std::abs(end - start) / dt;
  const double for_angle = std::ceil(fastest * dt / max_step_angle);
  const double for_curve = std::ceil(std::sqrt(acceleration * dt * dt / (8 * max_angle_error)));
  return static_cast<int>(std::max({1.0, for_angle, for_curve})) + 1;
}

std::unique_ptr<ObjectGeometry> Wheel::build(GeometryBuilder& builder,
                                             const std::string& label) const {
  const double step = two_pi / circle_segments;
  // Hub and rim are traced as static meshes, but their surfaces turn with the spokes: their
  // motion vectors run along their circles too.
  const auto turning = std::make_shared<WheelTurn>(*this, builder.scene().duration());
  // Hub: a fan around the centre, in world space (a disk looks the same however it turns).
  Mesh hub;
  hub.vertex(center_x, center_y, 0);
  for (int i = 0; i < circle_segments; ++i) {
    hub.vertex(center_x + hub_radius * std::cos(i * step),
               center_y + hub_radius * std::sin(i * step), 0);
    hub.triangle(0, 1 + i, 1 + (i + 1) % circle_segments);
  }
  if (hub_radius > 0) {
    builder.add_static(hub, builder.add_part({.name = label + ".hub", .color = hub_color, .motion = turning}));
  }

  // Rim: an annulus between the inner and outer circles, also rotation-invariant.
  Mesh rim;
  const double inner = rim_inner_radius();
  for (int i = 0; i < circle_segments; ++i) {
    const double c = std::cos(i * step), s = std::sin(i * step);
    rim.vertex(center_x + inner * c, center_y + inner * s, 0);
    rim.vertex(center_x + radius * c, center_y + radius * s, 0);
    const unsigned a = 2 * i, b = 2 * ((i + 1) % circle_segments);
    rim.triangle(a, a + 1, b + 1);
    rim.triangle(a, b + 1, b);
  }
  if (rim_width > 0) {
    builder.add_static(rim, builder.add_part({.name = label + ".rim", .color = rim_color, .motion = turning}));
  }

  // Spokes in object space around the origin; each frame's instance turns and places them.
  Mesh spoke_mesh;
  const double half = 0.5 * spoke_width, x0 = hub_radius, x1 = spoke_outer_x();
  for (int i = 0; i < spokes; ++i) {
    const double a = two_pi * i / spokes;
    const double c = std::cos(a), s = std::sin(a);
    auto rotate = [&](double x, double y) { return Vec3{c * x - s * y, s * x + c * y, 0}; };
    spoke_mesh.quad({rotate(x0, -half), rotate(x1, -half), rotate(x1, half), rotate(x0, half)});
  }
  const std::size_t part = builder.add_part({.name = label + ".spokes",
                                             .color = spoke_color,
                                             .hits = std::make_shared<QuadIndexHits>(spoke_color),
                                             .motion = turning});
  return std::make_unique<WheelGeometry>(*this, builder.scene().duration(), label,
                                         builder.object_scene(spoke_mesh), part);
}

std::string Wheel::exact_unsupported(const CameraDesc& camera) const {
  if (std::holds_alternative<PinholeProjection>(camera.projection)) {
    return "wheels seen by a pinhole camera project to ellipses, which it does not integrate";
  }
  return "";
}

}  // namespace shutter
