#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "filter/shutter.h"
#include "render/embree_device.h"
#include "render/mesh.h"
#include "render/object_geometry.h"
#include "render/part.h"
#include "scene/scene.h"

namespace shutter {

// The Embree geometry of a scene that does not change from frame to frame: static meshes
// (hubs, rims, checker planes) and the object-space scenes that moving parts instance (spokes,
// pickets), built once per render by the objects themselves; FrameScene asks each object's
// geometry to add its motion every frame.
class SceneGeometry {
 public:
  SceneGeometry(const EmbreeDevice& device, const Scene& scene);
  ~SceneGeometry();
  SceneGeometry(const SceneGeometry&) = delete;
  SceneGeometry& operator=(const SceneGeometry&) = delete;

  const EmbreeDevice& device() const { return device_; }
  const Scene& scene() const { return scene_; }
  // Embree works in float, whose spacing far from zero is coarser than a pixel: its geometry
  // and rays are placed relative to this point, the camera's position at time 0, so that
  // what the camera sees lies near zero wherever the scene is. Objects' instance transforms
  // and hit shading convert with it.
  const Vec3& origin() const { return origin_; }
  const std::vector<Part>& parts() const { return parts_; }
  // The part called `name`; throws std::out_of_range if there is none.
  const Part& part(const std::string& name) const;

  struct Attached {
    RTCGeometry geometry;
    std::size_t part;
  };
  // Static meshes, attached to every frame's top scene in this order.
  const std::vector<Attached>& static_geometry() const { return static_; }
  // What each object moves, in the scene's order (objects that do not move have none).
  const std::vector<std::unique_ptr<ObjectGeometry>>& moving() const { return moving_; }

  // Why a frame's motion cannot be built for the shutter's interval, naming the scene and
  // the object, or "" when it can.
  std::string motion_unsupported(double open, double close) const;
  // Throws InputError, naming the first such frame: checked before rendering, so that a
  // render never stops part-way through for it.
  void check_motion(const Shutter& shutter, const std::vector<std::int64_t>& frames) const;

 private:
  friend class GeometryBuilder;

  const EmbreeDevice& device_;
  const Scene& scene_;
  Vec3 origin_;
  std::vector<Part> parts_;
  std::vector<Attached> static_;
  std::vector<RTCScene> object_scenes_;
  std::vector<std::unique_ptr<ObjectGeometry>> moving_;
};

// What an object's build() may do to the render's geometry.
class GeometryBuilder {
 public:
  explicit GeometryBuilder(SceneGeometry& geometry) : g_(geometry) {}

  const Scene& scene() const { return g_.scene(); }
  const Vec3& origin() const { return g_.origin(); }

  // Adds a part with the next object id; returns its index.
  std::size_t add_part(Part part);
  // A mesh in world space, attached as `part` to every frame's scene, where it stays.
  void add_static(const Mesh& mesh, std::size_t part);
  // A scene of its own holding the mesh in object space, for each frame to instance with
  // motion; owned by the render's geometry.
  RTCScene object_scene(const Mesh& mesh);

 private:
  // The mesh as Embree geometry, its vertices less `shift`.
  RTCGeometry committed(const Mesh& mesh, const Vec3& shift);

  SceneGeometry& g_;
};

}  // namespace shutter
