#pragma once

#include "core/rendered_frame.h"
#include "render/part.h"
#include "scene/camera.h"

namespace shutter {

// The motion vectors of what one sample saw: the surface point of `part` at world position
// `hit` at time `seen_at` (seconds), followed a frame interval on and a frame interval back, and
// projected by the camera at each instant: forward = next − seen, backward = previous − seen,
// on the film with +v up (docs/passes.md). Taken from the sample's own instant, every vector
// starts where its sample saw the surface, inside the pixel, whatever the shutter. Parts that
// never move still move on the film when the camera does. A
// pinhole camera's point that an instant puts behind the pinhole has none. The sky has none
// either, and is not asked.
MotionVector sample_motion(const Camera& camera, const Part& part, const Vec3& hit,
                           double seen_at, double frame_interval);

}  // namespace shutter
