#include "render/scene_geometry.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace shutter {

namespace {

// Circles are polygons of this many sides: the radial error r·(1 − cos(π/n)) is under 5e-6 of
// the radius, far below a pixel at any resolution shutter allows.
constexpr int circle_segments = 1024;
// A checkerboard without an extent is a square this large; shading recomputes the hit point in
// double precision, so its size costs no accuracy.
constexpr double unbounded_extent = 1e5;

void push_xyz(std::vector<float>& v, double x, double y, double z) {
  v.push_back(static_cast<float>(x));
  v.push_back(static_cast<float>(y));
  v.push_back(static_cast<float>(z));
}

void push_triangle(std::vector<unsigned>& t, unsigned a, unsigned b, unsigned c) {
  t.push_back(a);
  t.push_back(b);
  t.push_back(c);
}

// A quad as two triangles; primitive 2i and 2i+1 belong to quad i, so primID / 2 is its index.
void push_quad(std::vector<float>& v, std::vector<unsigned>& t, const std::array<Vec3, 4>& c) {
  const auto base = static_cast<unsigned>(v.size() / 3);
  for (const Vec3& p : c) push_xyz(v, p.x, p.y, p.z);
  push_triangle(t, base, base + 1, base + 2);
  push_triangle(t, base, base + 2, base + 3);
}

}  // namespace

SceneGeometry::SceneGeometry(const EmbreeDevice& device, const Scene& scene)
    : device_(device), scene_(scene) {
  for (std::size_t i = 0; i < scene.wheels.size(); ++i) add_wheel(i, scene.wheels[i]);
  for (std::size_t i = 0; i < scene.fences.size(); ++i) add_fence(i, scene.fences[i]);
  for (std::size_t i = 0; i < scene.checkerboards.size(); ++i) {
    add_checkerboard(i, scene.checkerboards[i]);
  }
  device_.check("building the scene geometry");
}

SceneGeometry::~SceneGeometry() {
  for (auto& a : static_) rtcReleaseGeometry(a.geometry);
  for (RTCScene s : spokes_) rtcReleaseScene(s);
  for (RTCScene s : pickets_) rtcReleaseScene(s);
}

const Part& SceneGeometry::part(const std::string& name) const {
  for (const Part& p : parts_) {
    if (p.name == name) return p;
  }
  throw std::out_of_range("no part named " + name);
}

std::size_t SceneGeometry::add_part(Part part) {
  part.object_id = static_cast<std::uint32_t>(parts_.size() + 1);
  parts_.push_back(std::move(part));
  return parts_.size() - 1;
}

RTCGeometry SceneGeometry::mesh(const std::vector<float>& vertices,
                                const std::vector<unsigned>& triangles) {
  RTCGeometry g = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size() / 3));
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0,
                                                           RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                           triangles.size() / 3));
  std::copy(vertices.begin(), vertices.end(), v);
  std::copy(triangles.begin(), triangles.end(), t);
  rtcCommitGeometry(g);
  return g;
}

RTCScene SceneGeometry::object_scene(RTCGeometry geometry) {
  RTCScene s = rtcNewScene(device_.get());
  rtcAttachGeometry(s, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(s);
  return s;
}

void SceneGeometry::add_wheel(std::size_t index, const WheelDesc& w) {
  const std::string name = "wheel[" + std::to_string(index) + "]";
  const double step = 2.0 * std::numbers::pi / circle_segments;

  // Hub: a fan around the centre, in world space (a disk looks the same however it turns).
  std::vector<float> v;
  std::vector<unsigned> t;
  push_xyz(v, w.center_x, w.center_y, 0);
  for (int i = 0; i < circle_segments; ++i) {
    push_xyz(v, w.center_x + w.hub_radius * std::cos(i * step),
             w.center_y + w.hub_radius * std::sin(i * step), 0);
    push_triangle(t, 0, 1 + i, 1 + (i + 1) % circle_segments);
  }
  std::size_t hub = add_part({.name = name + ".hub", .color = w.hub_color});
  static_.push_back({mesh(v, t), hub});

  // Rim: an annulus between the inner and outer circles, also rotation-invariant.
  v.clear();
  t.clear();
  const double inner = w.rim_inner_radius();
  for (int i = 0; i < circle_segments; ++i) {
    const double c = std::cos(i * step), s = std::sin(i * step);
    push_xyz(v, w.center_x + inner * c, w.center_y + inner * s, 0);
    push_xyz(v, w.center_x + w.radius * c, w.center_y + w.radius * s, 0);
    const unsigned a = 2 * i, b = 2 * ((i + 1) % circle_segments);
    push_triangle(t, a, a + 1, b + 1);
    push_triangle(t, a, b + 1, b);
  }
  std::size_t rim = add_part({.name = name + ".rim", .color = w.rim_color});
  static_.push_back({mesh(v, t), rim});

  // Spokes in object space around the origin; FrameScene turns and places them.
  v.clear();
  t.clear();
  const double half = 0.5 * w.spoke_width, x0 = w.hub_radius, x1 = w.spoke_outer_x();
  for (int i = 0; i < w.spokes; ++i) {
    const double a = 2.0 * std::numbers::pi * i / w.spokes;
    const double c = std::cos(a), s = std::sin(a);
    auto rotate = [&](double x, double y) { return Vec3{c * x - s * y, s * x + c * y, 0}; };
    push_quad(v, t, {rotate(x0, -half), rotate(x1, -half), rotate(x1, half), rotate(x0, half)});
  }
  spokes_part_.push_back(
      add_part({.name = name + ".spokes", .kind = PartKind::Spokes, .color = w.spoke_color}));
  spokes_.push_back(object_scene(mesh(v, t)));
}

void SceneGeometry::add_fence(std::size_t index, const FenceDesc& f) {
  // Object space: the fence runs along +x with pickets standing up +y; FrameScene maps it onto
  // the fence's baseline and moves it.
  std::vector<float> v;
  std::vector<unsigned> t;
  for (int i = 0; i < f.pickets; ++i) {
    const double x0 = i * f.spacing, x1 = x0 + f.picket_width;
    push_quad(v, t, {Vec3{x0, 0, 0}, Vec3{x1, 0, 0}, Vec3{x1, f.height, 0}, Vec3{x0, f.height, 0}});
  }
  pickets_part_.push_back(add_part({.name = "fence[" + std::to_string(index) + "].pickets",
                                    .kind = PartKind::Pickets,
                                    .color = f.color}));
  pickets_.push_back(object_scene(mesh(v, t)));
}

void SceneGeometry::add_checkerboard(std::size_t index, const CheckerboardDesc& b) {
  const double e = b.extent > 0 ? b.extent : unbounded_extent;
  const double y = b.elevation;
  std::vector<float> v;
  std::vector<unsigned> t;
  push_quad(v, t, {Vec3{-e, y, -e}, Vec3{-e, y, e}, Vec3{e, y, e}, Vec3{e, y, -e}});
  std::size_t part = add_part({.name = "checkerboard[" + std::to_string(index) + "]",
                               .kind = PartKind::Checker,
                               .checker_colors = b.colors,
                               .check_size = b.check_size,
                               .elevation = y});
  static_.push_back({mesh(v, t), part});
}

}  // namespace shutter
