#pragma once

#include "filter/shutter.h"
#include "sampling/pixel_motion.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace shutter {

// Each pixel's motion during one frame's exposure (sampling/pixel_motion.h), from the objects'
// closed-form motion at the pixel's centre (SceneObject::film_motion) rather than from a pilot
// render: it costs a few projections per object and pixel, is exact where a pilot's few rays
// would miss thin or fast parts, and depends on nothing random, so frames stay deterministic.
class PixelMotionField {
 public:
  PixelMotionField(const Scene& scene, const Camera& film, const Shutter::Interval& interval,
                   double filter_radius);
  PixelMotion at(int px, int py) const;

 private:
  const Scene& scene_;
  const Camera& film_;
  Shutter::Interval interval_;
  double filter_radius_;
};

}  // namespace shutter
