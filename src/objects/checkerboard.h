#pragma once

#include <array>

#include "core/color.h"
#include "scene/scene_object.h"

namespace shutter {

class TomlReader;

// The plane y = elevation covered in square checks; bounded by `extent` (half-size in world
// units around the origin, 0 for the largest plane Embree handles well). It does not move.
struct Checkerboard final : SceneObject {
  double check_size = 1.0;
  double elevation = 0;
  double extent = 0;
  std::array<Color, 2> colors{Color{0.05f, 0.05f, 0.05f}, Color{0.95f, 0.95f, 0.95f}};

  // A [[checkerboard]] table of a scene file; the errors name the file, line and key.
  static Checkerboard read(TomlReader& table);

  std::unique_ptr<SceneObject> clone() const override {
    return std::make_unique<Checkerboard>(*this);
  }
  std::string_view kind() const override { return "checkerboard"; }
  std::unique_ptr<ObjectGeometry> build(GeometryBuilder& builder,
                                        const std::string& label) const override;
  std::optional<FilmMotion> film_motion(const Camera& film, Point2 at, double reach, double open,
                                        double close, double duration) const override;
  std::string exact_unsupported(const CameraDesc&) const override {
    return "a checkerboard to the horizon has no exact pixel areas here";
  }
  std::unique_ptr<ExactCoverage> exact(const ExactFrame&) const override;
};

}  // namespace shutter
