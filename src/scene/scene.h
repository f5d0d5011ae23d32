#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/color.h"
#include "core/vec3.h"
#include "scene/readout.h"
#include "scene/scene_object.h"

namespace shutter {

// Looks along -z at the plane z = 0; the image centre sees `center`, and the image spans
// `height` world units vertically (its width follows from the aspect ratio).
struct OrthographicProjection {
  double center_x = 0, center_y = 0;
  double height = 2.0;
};

struct PinholeProjection {
  Vec3 position{0, 0, 5};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_degrees = 45;  // vertical field of view
};

struct CameraDesc {
  std::variant<OrthographicProjection, PinholeProjection> projection;
  int width = 640;
  int height = 360;
  Vec3 velocity{};  // world units per second; a moving camera translates its rays
  Readout readout;  // the global shutter unless the scene asks for a rolling one
};

struct AnimationDesc {
  double fps = 24;
  int frames = 24;
  double shutter_angle = 0;  // degrees, the default the CLI can override
  // [tau, weight] points of a measured shutter curve (filter/shutter_curve.h), or none.
  std::vector<std::array<double, 2>> shutter_curve;
};

// A scene file's content: the camera, the animation, and the objects in the order the loader
// read them (kind by kind, in the order of objects/object_kinds.cpp). Copies are deep.
struct Scene {
  std::string source;  // the file it came from, for messages
  CameraDesc camera;
  AnimationDesc animation;
  Color background{0.1f, 0.1f, 0.1f};
  std::vector<std::unique_ptr<SceneObject>> objects;

  Scene() = default;
  Scene(const Scene& other);
  Scene& operator=(const Scene& other);
  Scene(Scene&&) = default;
  Scene& operator=(Scene&&) = default;

  double frame_duration() const { return 1.0 / animation.fps; }
  // The animation's length in seconds: a wheel's speed ramp runs over it.
  double duration() const { return animation.frames / animation.fps; }

  // Adds a copy of the object; returns the copy, for a test or tool to adjust.
  template <class Kind>
  Kind& add(const Kind& object) {
    objects.push_back(std::make_unique<Kind>(object));
    return static_cast<Kind&>(*objects.back());
  }

  // The objects of one kind, in order; object<Kind>(i) is the i-th, and throws
  // std::out_of_range when there are fewer.
  template <class Kind>
  std::vector<const Kind*> all() const {
    std::vector<const Kind*> out;
    for (const auto& o : objects) {
      if (const auto* k = dynamic_cast<const Kind*>(o.get())) out.push_back(k);
    }
    return out;
  }
  template <class Kind>
  Kind& object(std::size_t index) {
    for (const auto& o : objects) {
      if (auto* k = dynamic_cast<Kind*>(o.get()); k && index-- == 0) return *k;
    }
    throw std::out_of_range("the scene has too few objects of that kind");
  }
  template <class Kind>
  const Kind& object(std::size_t index) const {
    return const_cast<Scene&>(*this).object<Kind>(index);
  }

  // "wheel[0]": object `index`'s kind and its place among the objects of that kind.
  std::string label(std::size_t index) const;
};

}  // namespace shutter
