#pragma once

#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/point2.h"

namespace shutter {

// How far, in pixels, the parts of an object seen near a film point move across the film
// during one exposure: the slowest and the fastest of them, and the fastest one's shift.
struct FilmMotion {
  double slowest = 0, fastest = 0;
  Point2 shift{0, 0};
  // Whether the fastest part's edges run across its motion (a spoke's sides, a picket's), so
  // that its heading says which strata they cut; a texture's run every way.
  bool edges_across = true;
  // The fastest part across its motion, in film pixels: bars this wide repeating this far
  // apart (pickets, spokes), 0 for one bar; a width of 0 where it is not known.
  double bar_width = 0, bar_period = 0;
};

// The motion of parts that all shift by `shift` on the film.
inline FilmMotion film_motion_of(Point2 shift, bool edges_across = true) {
  const double distance = length(shift);
  return {distance, distance, shift, edges_across};
}

// The motion of parts that shift by `shift` on the film and whose edges all run along
// `edges` there (a picket's sides): only the shift across them changes what a sample sees, so
// that is the motion, with its edges across it.
inline FilmMotion film_motion_across(Point2 shift, Point2 edges) {
  const double edge_length = length(edges);
  if (edge_length == 0) return film_motion_of(shift);
  const Point2 normal{-edges.y / edge_length, edges.x / edge_length};
  const double across = shift.x * normal.x + shift.y * normal.y;
  return film_motion_of({across * normal.x, across * normal.y});
}

class Camera;
struct CameraDesc;
class GeometryBuilder;
class ObjectGeometry;
class ExactCoverage;
struct ExactFrame;

// One object of a scene, and everything the renderer asks of its kind: its Embree geometry and
// motion, how its hits shade, and its exact coverage of the film where it has one. The
// renderer never asks which kind an object is. Each kind is one file under objects/ and one
// line of objects/object_kinds.cpp, which also reads it from its scene-file table.
class SceneObject {
 public:
  virtual ~SceneObject() = default;
  virtual std::unique_ptr<SceneObject> clone() const = 0;

  // The kind's name, as its scene-file table is called: "wheel".
  virtual std::string_view kind() const = 0;

  // Adds the object's parts and meshes to a render's geometry, naming them after `label`
  // ("wheel[0]"); what it returns adds the object's motion to each frame's scene.
  virtual std::unique_ptr<ObjectGeometry> build(GeometryBuilder& builder,
                                                const std::string& label) const = 0;

  // How far its parts that can lie within `reach` pixels of film point `at` move across the
  // film during [open, close] (seconds) of an animation `duration` long, in closed form; nullopt
  // where none of it can be there. What --space-time motion shapes each pixel's strata to.
  virtual std::optional<FilmMotion> film_motion(const Camera& film, Point2 at, double reach,
                                                double open, double close,
                                                double duration) const = 0;

  // Why the exact integrator cannot integrate it as seen by this camera, or "" when it can.
  virtual std::string exact_unsupported(const CameraDesc& camera) const = 0;
  // Its coverage of the film during one frame's exposure; only asked when exact_unsupported()
  // is "".
  virtual std::unique_ptr<ExactCoverage> exact(const ExactFrame& frame) const = 0;
};

}  // namespace shutter
