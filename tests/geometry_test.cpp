#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "objects/fence.h"
#include "objects/wheel.h"
#include "render/frame_scene.h"
#include "render/scene_geometry.h"
#include "scene/camera.h"
#include "test_support.h"

namespace shutter {
namespace {

// Traces one ray straight down -z through world point (x, y) at ray time tau.
SampleValue probe(const FrameScene& scene, double x, double y, double tau = 0) {
  alignas(64) int valid[16] = {-1};
  alignas(64) RTCRayHit16 rays{};
  rays.ray.org_x[0] = static_cast<float>(x);
  rays.ray.org_y[0] = static_cast<float>(y);
  rays.ray.org_z[0] = 10.0f;
  rays.ray.dir_z[0] = -1.0f;
  rays.ray.tfar[0] = std::numeric_limits<float>::infinity();
  rays.ray.time[0] = static_cast<float>(tau);
  rays.ray.mask[0] = ~0u;
  rays.hit.geomID[0] = RTC_INVALID_GEOMETRY_ID;
  rays.hit.instID[0][0] = RTC_INVALID_GEOMETRY_ID;
  scene.intersect(valid, rays);
  SampleValue value;
  scene.shade(rays, 0, value);
  return value;
}

class WheelGeometry : public ::testing::Test {
 protected:
  Scene scene = testing::wheel_scene(0.7);
  EmbreeDevice device;
  SceneGeometry geometry{device, scene};
  const Wheel& wheel = scene.object<Wheel>(0);
  const double mid = 0.5 * (wheel.hub_radius + wheel.spoke_outer_x());

  double spoke_x(double angle) const { return mid * std::cos(angle); }
  double spoke_y(double angle) const { return mid * std::sin(angle); }
};

TEST_F(WheelGeometry, ARayThroughASpokeHitsItAndBetweenSpokesHitsBackground) {
  const double t = 0.3;
  const FrameScene frame(geometry, t, t);
  const double angle = wheel.angle_at(t, scene.duration());
  const auto spokes = geometry.part("wheel[0].spokes");
  for (int k = 0; k < wheel.spokes; ++k) {
    const double a = angle + 2 * std::numbers::pi * k / wheel.spokes;
    const SampleValue on = probe(frame, spoke_x(a), spoke_y(a));
    EXPECT_EQ(on.object, spokes.object_id) << "spoke " << k;
    EXPECT_EQ(on.signature, static_cast<std::uint32_t>(k));
    const double between = a + std::numbers::pi / wheel.spokes;
    EXPECT_EQ(probe(frame, spoke_x(between), spoke_y(between)).object, 0u) << "gap " << k;
  }
}

TEST_F(WheelGeometry, HubAndRimAreTheirOwnObjects) {
  const FrameScene frame(geometry, 0, 0);
  EXPECT_EQ(probe(frame, 0.01, 0.02).object, geometry.part("wheel[0].hub").object_id);
  EXPECT_EQ(probe(frame, 0, wheel.radius - 0.5 * wheel.rim_width).object,
            geometry.part("wheel[0].rim").object_id);
  EXPECT_EQ(probe(frame, 0, wheel.radius + 0.01).object, 0u);
}

TEST_F(WheelGeometry, ALaterTimeHasTurnedByExactlyTheSceneRotation) {
  const double t0 = 0.1, t1 = 0.25;
  const double a0 = wheel.angle_at(t0, scene.duration()), a1 = wheel.angle_at(t1, scene.duration());
  ASSERT_NEAR(a1 - a0, 2 * std::numbers::pi * 0.7 * 0.15, 1e-12);
  const FrameScene later(geometry, t1, t1);
  const auto spokes = geometry.part("wheel[0].spokes").object_id;
  EXPECT_EQ(probe(later, spoke_x(a1), spoke_y(a1)).object, spokes);
  EXPECT_EQ(probe(later, spoke_x(a0), spoke_y(a0)).object, 0u);  // the spoke has left
  // The spoke's edges sit where the rotation puts them, to a small fraction of its width.
  const double half_angle = std::asin(0.5 * wheel.spoke_width / mid);
  for (double side : {-1.0, 1.0}) {
    const double inside = a1 + side * half_angle * 0.98, outside = a1 + side * half_angle * 1.02;
    EXPECT_EQ(probe(later, spoke_x(inside), spoke_y(inside)).object, spokes);
    EXPECT_EQ(probe(later, spoke_x(outside), spoke_y(outside)).object, 0u);
  }
}

TEST_F(WheelGeometry, MotionBlurInterpolatesTheRotationAcrossTheShutter) {
  const double open = 0.2, close = 0.2 + 1.0 / 24;
  const FrameScene frame(geometry, open, close);
  const auto spokes = geometry.part("wheel[0].spokes").object_id;
  for (double tau : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    const double a = wheel.angle_at(open + tau * (close - open), scene.duration());
    EXPECT_EQ(probe(frame, spoke_x(a), spoke_y(a), tau).object, spokes) << "tau " << tau;
  }
}

// A fast accelerating wheel needs many motion steps, each under a quarter turn, and the
// interpolated angle must follow the quadratic angle curve between them.
TEST(WheelMotionSteps, FollowAnAcceleratingWheel) {
  Scene scene = testing::wheel_scene(0);
  scene.object<Wheel>(0).speed_start = 0;
  scene.object<Wheel>(0).speed_end = 40;
  scene.animation.frames = 24;  // one second at 24 fps: the ramp reaches 40 rev/s at t = 1
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const double open = 0.9, close = open + 1.0 / 24;
  const FrameScene frame(geometry, open, close);
  const Wheel& w = scene.object<Wheel>(0);
  const double turned = w.angle_at(close, scene.duration()) - w.angle_at(open, scene.duration());
  EXPECT_GE(w.motion_steps(open, close, scene.duration()) - 1,
            std::ceil(turned / (0.5 * std::numbers::pi)));
  const double mid = 0.5 * (w.hub_radius + w.spoke_outer_x());
  const auto spokes = geometry.part("wheel[0].spokes").object_id;
  for (double tau = 0; tau <= 1.0; tau += 1.0 / 37) {
    const double a = w.angle_at(open + tau * (close - open), scene.duration());
    EXPECT_EQ(probe(frame, mid * std::cos(a), mid * std::sin(a), tau).object, spokes)
        << "tau " << tau;
  }
}

TEST(FenceGeometry, PicketsTranslateWithTheirVelocity) {
  Scene scene;
  scene.source = "fence";
  Fence fence;
  fence.pickets = 4;
  fence.picket_width = 0.1;
  fence.spacing = 0.5;
  fence.origin = {0, 0, 0};
  fence.direction = {1, 0, 0};
  fence.velocity = 2.0;
  scene.add(fence);
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto pickets = geometry.part("fence[0].pickets").object_id;
  // The fence stands in the plane z = 0, so rays down -z meet its pickets face-on.
  const FrameScene at0(geometry, 0, 0), at_quarter(geometry, 0.25, 0.25);
  // Picket i spans x in [0.5 i, 0.5 i + 0.1] at t = 0.
  const SampleValue a = probe(at0, 1.05, 0.5);
  EXPECT_EQ(a.object, pickets);
  EXPECT_EQ(a.signature, 2u);
  EXPECT_EQ(probe(at0, 1.3, 0.5).object, 0u);
  EXPECT_EQ(probe(at0, 1.05, 1.1).object, 0u);  // above the pickets
  EXPECT_EQ(probe(at0, 1.55, 0.5).signature, 3u);
  const SampleValue b = probe(at_quarter, 1.55, 0.5);  // moved by 0.5: picket 2 is at 1.5
  EXPECT_EQ(b.object, pickets);
  EXPECT_EQ(b.signature, 2u);
}

}  // namespace
}  // namespace shutter

namespace shutter {
namespace {

// project() is the inverse of ray(): a point along the ray of film position (fx, fy) at time t
// lands back on (fx, fy). Both kinds of camera, moving, at a resolution other than the scene's.
TEST(Camera, ProjectInvertsRay) {
  CameraDesc pinhole{
      .projection =
          PinholeProjection{.position = {0.3, 0.9, 2}, .look_at = {-6, 0.6, -4}, .fov_degrees = 50},
      .velocity = {0.2, 0, -1}};
  CameraDesc ortho{
      .projection = OrthographicProjection{.center_x = 0.4, .center_y = -0.2, .height = 2.4},
      .velocity = {0.5, -0.25, 0}};
  for (const CameraDesc* desc : {&pinhole, &ortho}) {
    const Camera camera(*desc, 320, 200);
    for (double t : {0.0, 0.7}) {
      for (auto [fx, fy] :
           {std::pair{0.0, 0.0}, std::pair{160.5, 100.25}, std::pair{319.0, 13.0}}) {
        const Ray r = camera.ray(fx, fy, t);
        const Point2 back = camera.project(r.origin + r.direction * 3.7, t);
        EXPECT_NEAR(back.x, fx, 1e-9);
        EXPECT_NEAR(back.y, fy, 1e-9);
      }
    }
  }
  EXPECT_DOUBLE_EQ(Camera(ortho, 320, 200).pixels_per_unit(), 200 / 2.4);
}

}  // namespace
}  // namespace shutter
