#pragma once

#include "core/vec3.h"
#include "scene/scene.h"

namespace shutter {

struct Ray {
  Vec3 origin;
  Vec3 direction;
};

// Maps film positions (pixels, y down, (0, 0) the top-left corner of the image) at a time to
// world rays. The resolution may differ from the scene's: the vertical extent (orthographic
// height or pinhole field of view) is kept and the width follows the aspect ratio.
class Camera {
 public:
  Camera(const CameraDesc& desc, int width, int height);
  Ray ray(double film_x, double film_y, double time) const;

 private:
  CameraDesc desc_;
  bool orthographic_;
  double inv_width_, inv_height_, aspect_;
  Vec3 right_, up_, forward_;  // pinhole basis, scaled to the film at unit distance
};

}  // namespace shutter
