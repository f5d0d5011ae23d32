#include "render/frame_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/hash.h"

namespace shutter {

namespace {

// Slerp between two quaternion steps rotates at constant speed, which is exact for a constant
// spin; under acceleration it deviates from the true angle by α·Δt²/8 per step. Steps are added
// until that is below this many radians, and never span more than a quarter turn (slerp takes
// the shortest arc, so a step of half a turn or more would spin backwards).
constexpr double max_angle_error = 1e-5;
constexpr double max_step_angle = 0.5 * std::numbers::pi;
constexpr int max_time_steps = RTC_MAX_TIME_STEP_COUNT;

int wheel_time_steps_for(const WheelDesc& w, double open, double close) {
  const double dt = close - open;
  if (dt <= 0) return 1;
  const double fastest = std::max(std::abs(w.angular_speed_at(open)),
                                  std::abs(w.angular_speed_at(close)));
  const double acceleration =
      std::abs(w.angular_speed_at(close) - w.angular_speed_at(open)) / dt;
  const double for_angle = std::ceil(fastest * dt / max_step_angle);
  const double for_curve = std::ceil(std::sqrt(acceleration * dt * dt / (8 * max_angle_error)));
  return static_cast<int>(std::max({1.0, for_angle, for_curve})) + 1;
}

RTCQuaternionDecomposition rotation_about_z(double angle, double cx, double cy) {
  RTCQuaternionDecomposition q;
  rtcInitQuaternionDecomposition(&q);
  rtcQuaternionDecompositionSetQuaternion(&q, static_cast<float>(std::cos(0.5 * angle)), 0.0f,
                                          0.0f, static_cast<float>(std::sin(0.5 * angle)));
  rtcQuaternionDecompositionSetTranslation(&q, static_cast<float>(cx), static_cast<float>(cy),
                                           0.0f);
  return q;
}

}  // namespace

FrameScene::FrameScene(const SceneGeometry& geometry, double open, double close)
    : geometry_(geometry),
      parts_(geometry.parts()),
      background_(geometry.scene().background),
      scene_(rtcNewScene(geometry.device().get())) {
  for (const auto& s : geometry.static_geometry()) {
    rtcAttachGeometryByID(scene_, s.geometry, static_cast<unsigned>(part_of_geometry_.size()));
    part_of_geometry_.push_back(s.part);
  }
  for (std::size_t i = 0; i < geometry.scene().wheels.size(); ++i) add_wheel(i, open, close);
  for (std::size_t i = 0; i < geometry.scene().fences.size(); ++i) add_fence(i, open, close);
  rtcCommitScene(scene_);
  geometry.device().check("building a frame's scene");
}

FrameScene::~FrameScene() { rtcReleaseScene(scene_); }

unsigned FrameScene::attach(RTCGeometry g, std::size_t part) {
  rtcCommitGeometry(g);
  const auto id = static_cast<unsigned>(part_of_geometry_.size());
  rtcAttachGeometryByID(scene_, g, id);
  rtcReleaseGeometry(g);
  part_of_geometry_.push_back(part);
  return id;
}

void FrameScene::add_wheel(std::size_t index, double open, double close) {
  const WheelDesc& w = geometry_.scene().wheels[index];
  const int steps = wheel_time_steps_for(w, open, close);
  if (steps > max_time_steps) {
    throw InputError(geometry_.scene().source + ": wheel[" + std::to_string(index) +
                     "] turns too fast for this shutter: it needs " + std::to_string(steps) +
                     " motion steps per frame and Embree allows " +
                     std::to_string(max_time_steps) + "; shorten the shutter or slow the wheel");
  }
  wheel_steps_.push_back(steps);
  RTCGeometry inst = rtcNewGeometry(geometry_.device().get(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(inst, geometry_.spokes_scene(index));
  // The step count must be set before the per-step transforms.
  rtcSetGeometryTimeStepCount(inst, static_cast<unsigned>(steps));
  for (int s = 0; s < steps; ++s) {
    const double t = steps == 1 ? open : open + (close - open) * s / (steps - 1);
    const RTCQuaternionDecomposition q = rotation_about_z(w.angle_at(t), w.center_x, w.center_y);
    rtcSetGeometryTransformQuaternion(inst, static_cast<unsigned>(s), &q);
  }
  attach(inst, geometry_.spokes_part(index));
}

void FrameScene::add_fence(std::size_t index, double open, double close) {
  const FenceDesc& f = geometry_.scene().fences[index];
  const int steps = close > open ? 2 : 1;
  const Vec3 up{0, 1, 0};
  const Vec3 normal = cross(f.direction, up);
  RTCGeometry inst = rtcNewGeometry(geometry_.device().get(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(inst, geometry_.pickets_scene(index));
  rtcSetGeometryTimeStepCount(inst, static_cast<unsigned>(steps));
  for (int s = 0; s < steps; ++s) {
    const double t = s == 0 ? open : close;
    const Vec3 origin = f.origin + f.direction * (f.velocity * t);
    const float m[12] = {
        static_cast<float>(f.direction.x), static_cast<float>(f.direction.y),
        static_cast<float>(f.direction.z), 0.0f, 1.0f, 0.0f,
        static_cast<float>(normal.x), static_cast<float>(normal.y),
        static_cast<float>(normal.z), static_cast<float>(origin.x),
        static_cast<float>(origin.y), static_cast<float>(origin.z)};
    rtcSetGeometryTransform(inst, static_cast<unsigned>(s), RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m);
  }
  attach(inst, geometry_.pickets_part(index));
}

void FrameScene::intersect(const int* valid, RTCRayHit16& rays) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Packets are 4x4 neighbouring pixels at one sample index: coherent, which Embree's packet
  // traversal exploits only when told.
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid, scene_, &context, &rays);
}

std::uint32_t FrameScene::checker_parity(const Part& checker, const RTCRayHit16& rays,
                                         int lane) {
  // Recompute the hit on the exact plane in double precision: the huge quad's float hit
  // distance is too coarse for checks near the camera.
  const double oy = rays.ray.org_y[lane], dy = rays.ray.dir_y[lane];
  const double t = (checker.elevation - oy) / dy;
  const double x = rays.ray.org_x[lane] + t * rays.ray.dir_x[lane];
  const double z = rays.ray.org_z[lane] + t * rays.ray.dir_z[lane];
  const auto cx = static_cast<long long>(std::floor(x / checker.check_size));
  const auto cz = static_cast<long long>(std::floor(z / checker.check_size));
  return static_cast<std::uint32_t>((cx + cz) & 1);
}

void FrameScene::shade(const RTCRayHit16& rays, int lane, SampleValue& value) const {
  const Part* part = part_hit(rays, lane);
  if (!part) {
    value = {.color = background_};
    return;
  }
  value.color = part->color;
  value.object = part->object_id;
  value.signature = 0;
  switch (part->kind) {
    case PartKind::Solid:
      break;
    case PartKind::Spokes:
    case PartKind::Pickets:
      value.signature = rays.hit.primID[lane] / 2;
      break;
    case PartKind::Checker:
      value.signature = checker_parity(*part, rays, lane);
      value.color = part->checker_colors[value.signature];
      break;
  }
  value.trace_hash = static_cast<std::uint32_t>(
      mix64((static_cast<std::uint64_t>(value.object) << 32) | value.signature));
}

}  // namespace shutter
