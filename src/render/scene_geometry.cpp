#include "render/scene_geometry.h"

#include <algorithm>
#include <stdexcept>

#include "core/error.h"

namespace shutter {

namespace {

Vec3 camera_position(const CameraDesc& camera) {
  if (const auto* o = std::get_if<OrthographicProjection>(&camera.projection)) {
    return {o->center_x, o->center_y, 0};
  }
  return std::get<PinholeProjection>(camera.projection).position;
}

}  // namespace

SceneGeometry::SceneGeometry(const EmbreeDevice& device, const Scene& scene)
    : device_(device), scene_(scene), origin_(camera_position(scene.camera)) {
  GeometryBuilder builder(*this);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (auto moving = scene.objects[i]->build(builder, scene.label(i))) {
      moving_.push_back(std::move(moving));
    }
  }
  device_.check("building the scene geometry");
}

SceneGeometry::~SceneGeometry() {
  moving_.clear();
  for (auto& a : static_) rtcReleaseGeometry(a.geometry);
  for (RTCScene s : object_scenes_) rtcReleaseScene(s);
}

std::string SceneGeometry::motion_unsupported(double open, double close) const {
  for (const auto& moving : moving_) {
    if (std::string why = moving->motion_unsupported(open, close); !why.empty()) {
      return scene_.source + ": " + why;
    }
  }
  return "";
}

void SceneGeometry::check_motion(const Shutter& shutter,
                                 const std::vector<std::int64_t>& frames) const {
  for (const std::int64_t frame : frames) {
    const Shutter::Interval interval =
        shutter.span_of(frame, scene_.frame_duration(), scene_.camera.readout.skew);
    if (const std::string why = motion_unsupported(interval.open, interval.close); !why.empty()) {
      throw InputError(why + " (first at frame " + std::to_string(frame) + ")");
    }
  }
}

const Part& SceneGeometry::part(const std::string& name) const {
  for (const Part& p : parts_) {
    if (p.name == name) return p;
  }
  throw std::out_of_range("no part named " + name);
}

std::size_t GeometryBuilder::add_part(Part part) {
  part.object_id = static_cast<std::uint32_t>(g_.parts_.size() + 1);
  g_.parts_.push_back(std::move(part));
  return g_.parts_.size() - 1;
}

RTCGeometry GeometryBuilder::committed(const Mesh& mesh, const Vec3& shift) {
  RTCGeometry g = rtcNewGeometry(g_.device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v =
      static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                  3 * sizeof(float), mesh.vertices.size() / 3));
  auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0,
                                                           RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                           mesh.triangles.size() / 3));
  for (std::size_t i = 0; i < mesh.vertices.size(); i += 3) {
    v[i] = static_cast<float>(mesh.vertices[i] - shift.x);
    v[i + 1] = static_cast<float>(mesh.vertices[i + 1] - shift.y);
    v[i + 2] = static_cast<float>(mesh.vertices[i + 2] - shift.z);
  }
  std::copy(mesh.triangles.begin(), mesh.triangles.end(), t);
  rtcCommitGeometry(g);
  return g;
}

void GeometryBuilder::add_static(const Mesh& mesh, std::size_t part) {
  g_.static_.push_back({committed(mesh, g_.origin_), part});
}

RTCScene GeometryBuilder::object_scene(const Mesh& mesh) {
  RTCScene s = rtcNewScene(g_.device_.get());
  RTCGeometry geometry = committed(mesh, {});
  rtcAttachGeometry(s, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(s);
  g_.object_scenes_.push_back(s);
  return s;
}

}  // namespace shutter
