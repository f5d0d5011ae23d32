#pragma once

#include "filter/shutter.h"
#include "sampling/pixel_motion.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace shutter {

// The motion of a block of pixels during one frame's exposure (sampling/pixel_motion.h), from
// the objects' closed-form motion at the block's centre, out to its filter squares' corners
// (SceneObject::film_motion), rather than from a pilot render: it costs a few projections per
// object and block, is exact where a pilot's few rays would miss thin or fast parts, and
// depends on nothing random, so frames stay deterministic. The renderer asks per 4x4 packet:
// across four pixels a wheel's speed changes by a few percent, far less than the strata's
// choices are apart, and a block where still and moving parts meet counts as mixed.
class PixelMotionField {
 public:
  PixelMotionField(const Scene& scene, const Camera& film, const Shutter::Interval& interval,
                   double filter_radius);
  // The block of side × side pixels from (px, py).
  PixelMotion at(int px, int py, int side) const;

 private:
  const Scene& scene_;
  const Camera& film_;
  Shutter::Interval interval_;
  double filter_radius_;
};

}  // namespace shutter
