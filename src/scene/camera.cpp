#include "scene/camera.h"

#include <cmath>
#include <numbers>

namespace shutter {

namespace {
// Orthographic rays start this far in front of the z = 0 plane, beyond any object.
constexpr double orthographic_distance = 1e4;
}  // namespace

Camera::Camera(const CameraDesc& desc, int width, int height)
    : desc_(desc),
      orthographic_(std::holds_alternative<OrthographicProjection>(desc.projection)),
      inv_width_(1.0 / width),
      inv_height_(1.0 / height),
      aspect_(static_cast<double>(width) / height),
      half_width_px_(0.5 * width),
      half_height_px_(0.5 * height) {
  if (const auto* p = std::get_if<PinholeProjection>(&desc.projection)) {
    const double half_height = std::tan(0.5 * p->fov_degrees * std::numbers::pi / 180.0);
    forward_ = normalize(p->look_at - p->position);
    right_ = normalize(cross(forward_, p->up)) * (half_height * aspect_);
    up_ = normalize(cross(right_, forward_)) * half_height;
    inverse_right_squared_ = 1.0 / dot(right_, right_);
    inverse_up_squared_ = 1.0 / dot(up_, up_);
  } else {
    pixels_per_unit_ = height / std::get<OrthographicProjection>(desc.projection).height;
  }
}

Ray Camera::ray(double film_x, double film_y, double time) const {
  const double sx = 2.0 * film_x * inv_width_ - 1.0;   // -1 left, +1 right
  const double sy = 1.0 - 2.0 * film_y * inv_height_;  // -1 bottom, +1 top
  const Vec3 shift = desc_.velocity * time;
  if (orthographic_) {
    const auto& o = std::get<OrthographicProjection>(desc_.projection);
    const double half = 0.5 * o.height;
    return {Vec3{o.center_x + sx * half * aspect_, o.center_y + sy * half, orthographic_distance} +
                shift,
            Vec3{0, 0, -1}};
  }
  const auto& p = std::get<PinholeProjection>(desc_.projection);
  return {p.position + shift, forward_ + right_ * sx + up_ * sy};
}

double Camera::pixels_per_unit() const { return pixels_per_unit_; }

}  // namespace shutter
