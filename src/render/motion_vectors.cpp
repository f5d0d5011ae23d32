#include "render/motion_vectors.h"

namespace shutter {

MotionVector sample_motion(const Camera& camera, const Part& part, const Vec3& hit,
                           double seen_at, double frame_interval) {
  const double times[3] = {seen_at, seen_at + frame_interval, seen_at - frame_interval};
  Point2 film[3];
  for (int i = 0; i < 3; ++i) {
    const Vec3 p = part.motion ? part.motion->moved(hit, seen_at, times[i]) : hit;
    if (!camera.orthographic() && camera.depth(p, times[i]) <= 0) return {};
    film[i] = camera.project(p, times[i]);
  }
  // The film's y runs down; the vectors' v runs up.
  return {.forward_u = static_cast<float>(film[1].x - film[0].x),
          .forward_v = static_cast<float>(film[0].y - film[1].y),
          .backward_u = static_cast<float>(film[2].x - film[0].x),
          .backward_v = static_cast<float>(film[0].y - film[2].y)};
}

}  // namespace shutter
