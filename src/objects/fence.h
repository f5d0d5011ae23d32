#pragma once

#include "core/color.h"
#include "core/vec3.h"
#include "scene/scene_object.h"

namespace shutter {

class TomlReader;

// Vertical rectangular pickets standing on a baseline, all in one plane, moving along it.
struct Fence final : SceneObject {
  int pickets = 40;
  double picket_width = 0.1;
  double spacing = 0.25;  // centre-to-centre distance along the fence
  double height = 1.0;
  Vec3 origin{0, 0, 0};     // bottom-left corner of the first picket
  Vec3 direction{1, 0, 0};  // along the fence, horizontal; normalised by the loader
  double velocity = 0;      // world units per second along direction
  Color color{0.9f, 0.9f, 0.9f};

  // A [[fence]] table of a scene file; the errors name the file, line and key.
  static Fence read(TomlReader& table);

  std::unique_ptr<SceneObject> clone() const override { return std::make_unique<Fence>(*this); }
  std::string_view kind() const override { return "fence"; }
  std::unique_ptr<ObjectGeometry> build(GeometryBuilder& builder,
                                        const std::string& label) const override;
  std::optional<FilmMotion> film_motion(const Camera& film, Point2 at, double reach, double open,
                                        double close, double duration) const override;
  std::string exact_unsupported(const CameraDesc&) const override { return ""; }
  std::unique_ptr<ExactCoverage> exact(const ExactFrame& frame) const override;
};

}  // namespace shutter
