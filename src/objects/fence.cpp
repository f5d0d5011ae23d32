#include "objects/fence.h"

#include <cmath>

#include "render/frame_scene.h"
#include "render/scene_geometry.h"
#include "scene/scene_limits.h"
#include "scene/toml_reader.h"

namespace shutter {

namespace {

// Every picket slides along the fence at its velocity.
class FenceSlide final : public PartMotion {
 public:
  explicit FenceSlide(const Vec3& velocity) : velocity_(velocity) {}
  Vec3 moved(const Vec3& p, double from, double to) const override {
    return p + velocity_ * (to - from);
  }

 private:
  Vec3 velocity_;
};

// The pickets' object-space scene, along +x with pickets standing up +y; each frame's instance
// maps it onto the fence's baseline and moves it, with two matrix steps (exact for its linear
// motion).
class FenceGeometry final : public ObjectGeometry {
 public:
  FenceGeometry(const Fence& fence, RTCScene pickets, std::size_t part)
      : fence_(fence), pickets_(pickets), part_(part) {}

  void add_motion(FrameScene& frame, double open, double close) const override {
    const Fence& f = fence_;
    const int steps = close > open ? 2 : 1;
    const Vec3 up{0, 1, 0};
    const Vec3 normal = cross(f.direction, up);
    RTCGeometry inst = rtcNewGeometry(frame.geometry().device().get(), RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, pickets_);
    rtcSetGeometryTimeStepCount(inst, static_cast<unsigned>(steps));
    for (int s = 0; s < steps; ++s) {
      const double t = s == 0 ? open : close;
      const Vec3 origin = f.origin + f.direction * (f.velocity * t) - frame.geometry().origin();
      const float m[12] = {static_cast<float>(f.direction.x),
                           static_cast<float>(f.direction.y),
                           static_cast<float>(f.direction.z),
                           0.0f,
                           1.0f,
                           0.0f,
                           static_cast<float>(normal.x),
                           static_cast<float>(normal.y),
                           static_cast<float>(normal.z),
                           static_cast<float>(origin.x),
                           static_cast<float>(origin.y),
                           static_cast<float>(origin.z)};
      rtcSetGeometryTransform(inst, static_cast<unsigned>(s), RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m);
    }
    frame.attach(inst, part_);
  }

 private:
  const Fence& fence_;
  RTCScene pickets_;
  std::size_t part_;
};

}  // namespace

Fence Fence::read(TomlReader& t) {
  Fence f;
  f.pickets = static_cast<int>(t.integer("pickets", f.pickets, 1, 100'000));
  f.picket_width = t.number("picket_width", f.picket_width, 1e-9, world_limit);
  f.spacing = t.number("spacing", f.spacing, 1e-9, world_limit);
  if (f.spacing <= f.picket_width) t.fail("spacing", "must exceed picket_width (pickets overlap)");
  f.height = t.number("height", f.height, 1e-9, world_limit);
  f.origin = t.vec3("origin", f.origin, world_limit);
  f.direction = t.vec3("direction", f.direction, world_limit);
  if (std::abs(f.direction.y) > 1e-12 || length(f.direction) < 1e-9) {
    t.fail("direction", "must be a non-zero horizontal vector [x, 0, z]");
  }
  f.direction = normalize(f.direction);
  f.velocity = t.number("velocity", f.velocity, -world_limit, world_limit);
  f.color = t.color("color", f.color);
  t.finish();
  return f;
}

std::unique_ptr<ObjectGeometry> Fence::build(GeometryBuilder& builder,
                                             const std::string& label) const {
  Mesh mesh;
  for (int i = 0; i < pickets; ++i) {
    const double x0 = i * spacing, x1 = x0 + picket_width;
    mesh.quad({Vec3{x0, 0, 0}, Vec3{x1, 0, 0}, Vec3{x1, height, 0}, Vec3{x0, height, 0}});
  }
  const std::size_t part = builder.add_part(
      {.name = label + ".pickets",
       .color = color,
       .hits = std::make_shared<QuadIndexHits>(color),
       .motion = std::make_shared<FenceSlide>(direction * velocity)});
  return std::make_unique<FenceGeometry>(*this, builder.object_scene(mesh), part);
}

}  // namespace shutter
