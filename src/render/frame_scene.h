#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "render/sample_value.h"
#include "render/scene_geometry.h"

namespace shutter {

// How Embree traverses a frame's scene. Fast is its default. Watertight (Embree's robust mode)
// does not let a ray that passes exactly through an edge shared by two triangles miss both:
// what a sampler whose positions lie on a lattice through pixel corners needs, since meshes'
// vertices and edges lie there too (a hub's triangle fan centred on a pixel corner shows as
// lines of background across the hub otherwise). It costs a few per cent, which samplers at
// random positions, that meet an edge exactly with probability zero, need not pay.
enum class Traversal { Fast, Watertight };

// The scene as Embree sees it during one frame's shutter interval [open, close] (seconds):
// ray time 0 is the opening, 1 the closing. The render's static meshes, plus whatever each
// object moves in the interval, as instances with motion steps. Building one takes well
// under a millisecond, so every frame gets its own.
class FrameScene {
 public:
  FrameScene(const SceneGeometry& geometry, double open, double close,
             Traversal traversal = Traversal::Fast);
  ~FrameScene();
  FrameScene(const FrameScene&) = delete;
  FrameScene& operator=(const FrameScene&) = delete;

  // For objects adding their motion: the render's geometry (its device and scene), and an
  // instance to attach as `part`, which this scene then owns.
  const SceneGeometry& geometry() const { return geometry_; }
  void attach(RTCGeometry instance, std::size_t part);

  // The largest z any of its geometry reaches during the interval (-inf for none).
  double top_z() const { return top_z_; }

  // Intersects a packet of 16 rays; `valid` holds -1 for active lanes, 0 for the others.
  void intersect(const int* valid, RTCRayHit16& rays) const;
  // The value of lane `lane` after intersect(), written in place: returned by value, the
  // 24-byte struct is stored field by field and reloaded whole, a store-forwarding stall on
  // the adaptive integrators' hot path.
  void shade(const RTCRayHit16& rays, int lane, SampleValue& value) const;
  // Only the colour of lane `lane`, which hit `part` (part_hit()): all the pattern integrator
  // needs for its beauty, inline because it is asked once per sample.
  Color color_of(const Part* part, const RTCRayHit16& rays, int lane) const {
    if (!part) return background_;
    return part->varies ? part->hits->color(rays, lane) : part->color;
  }

  // The part lane `lane` hit, or null for the background.
  const Part* part_hit(const RTCRayHit16& rays, int lane) const {
    const unsigned geom = rays.hit.geomID[lane];
    if (geom == RTC_INVALID_GEOMETRY_ID) return nullptr;
    const unsigned inst = rays.hit.instID[0][lane];
    return &parts_[part_of_geometry_[inst != RTC_INVALID_GEOMETRY_ID ? inst : geom]];
  }

 private:

  const SceneGeometry& geometry_;
  const std::vector<Part>& parts_;
  Color background_;
  RTCScene scene_;
  std::vector<std::size_t> part_of_geometry_;  // indexed by top-level geomID
  double top_z_;
};

}  // namespace shutter
