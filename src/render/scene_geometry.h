#pragma once

#include <embree3/rtcore.h>

#include <array>
#include <string>
#include <vector>

#include "core/color.h"
#include "render/embree_device.h"
#include "scene/scene.h"

namespace shutter {

// How a part turns an Embree hit into a sample's colour and signature.
enum class PartKind { Solid, Spokes, Pickets, Checker };

struct Part {
  std::string name;  // "wheel[0].spokes", for messages and tests
  PartKind kind = PartKind::Solid;
  std::uint32_t object_id = 0;  // 1-based; 0 is the background
  Color color;
  std::array<Color, 2> checker_colors{};
  double check_size = 1;
  double elevation = 0;
};

// The Embree geometry of a scene that does not change from frame to frame: static meshes
// (hubs, rims, checker planes) and the object-space scenes that moving parts instance (spokes,
// pickets). Built once per render; FrameScene adds each frame's motion on top.
class SceneGeometry {
 public:
  SceneGeometry(const EmbreeDevice& device, const Scene& scene);
  ~SceneGeometry();
  SceneGeometry(const SceneGeometry&) = delete;
  SceneGeometry& operator=(const SceneGeometry&) = delete;

  const EmbreeDevice& device() const { return device_; }
  const Scene& scene() const { return scene_; }
  const std::vector<Part>& parts() const { return parts_; }
  // The part called `name`; throws std::out_of_range if there is none.
  const Part& part(const std::string& name) const;

  struct Attached {
    RTCGeometry geometry;
    std::size_t part;
  };
  // Static meshes, attached to every frame's top scene in this order.
  const std::vector<Attached>& static_geometry() const { return static_; }
  // Object-space scenes for each wheel's spokes and each fence's pickets.
  RTCScene spokes_scene(std::size_t wheel) const { return spokes_[wheel]; }
  std::size_t spokes_part(std::size_t wheel) const { return spokes_part_[wheel]; }
  RTCScene pickets_scene(std::size_t fence) const { return pickets_[fence]; }
  std::size_t pickets_part(std::size_t fence) const { return pickets_part_[fence]; }

 private:
  std::size_t add_part(Part part);
  RTCGeometry mesh(const std::vector<float>& vertices, const std::vector<unsigned>& triangles);
  RTCScene object_scene(RTCGeometry geometry);
  void add_wheel(std::size_t index, const WheelDesc& wheel);
  void add_fence(std::size_t index, const FenceDesc& fence);
  void add_checkerboard(std::size_t index, const CheckerboardDesc& board);

  const EmbreeDevice& device_;
  const Scene& scene_;
  std::vector<Part> parts_;
  std::vector<Attached> static_;
  std::vector<RTCScene> spokes_, pickets_;
  std::vector<std::size_t> spokes_part_, pickets_part_;
};

}  // namespace shutter
