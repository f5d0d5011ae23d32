// How far the fence's pickets move across the film near a film point during one exposure.
#include <cmath>

#include "objects/fence.h"
#include "scene/camera.h"

namespace shutter {

std::optional<FilmMotion> Fence::film_motion(const Camera& film, Point2 at, double reach,
                                             double open, double close, double) const {
  const Vec3 up{0, 1, 0};
  const auto p = film.on_plane(at, open, origin, cross(direction, up));
  if (!p) return std::nullopt;
  const Vec3 shift = direction * (velocity * (close - open));
  const auto moving = film.film_shift(*p, open, *p + shift, close);
  if (!moving) return std::nullopt;
  // Whether any picket can come near: the point's place along the fence and up it, in the
  // fence's own frame at the shutter's two ends, with the reach taken at the film's scale here.
  const auto scale = film.film_shift(*p, open, *p + up, open);
  const double pixels_per_unit = scale ? length(*scale) : 0;
  const double r = pixels_per_unit > 0 ? reach / pixels_per_unit : 0;
  const double height_here = p->y - origin.y;
  const double along_open = dot(*p - origin, direction) - velocity * open;
  const double along_close = along_open - velocity * (close - open);
  const double fence_length = (pickets - 1) * spacing + picket_width;
  if (height_here < -r || height_here > height + r || std::max(along_open, along_close) < -r ||
      std::min(along_open, along_close) > fence_length + r) {
    return std::nullopt;
  }
  // The pickets' sides run up the fence, which the film shows along `scale` here.
  FilmMotion motion = scale ? film_motion_across(*moving, *scale) : film_motion_of(*moving);
  if (const auto along = film.film_shift(*p, open, *p + direction * spacing, open)) {
    motion.bar_period = length(*along);
    motion.bar_width = motion.bar_period * picket_width / spacing;
  }
  return motion;
}

}  // namespace shutter
