#include "scene/camera.h"

#include <cmath>
#include <numbers>

namespace shutter {

Camera::Camera(const CameraDesc& desc, int width, int height)
    : desc_(desc),
      orthographic_(std::holds_alternative<OrthographicProjection>(desc.projection)),
      ray_velocity_(orthographic_ ? Vec3{desc.velocity.x, desc.velocity.y, 0} : desc.velocity),
      half_width_px_(0.5 * width),
      half_height_px_(0.5 * height) {
  // The film spans s = -1 (left, bottom) to +1 (right, top): sx = 2x/width - 1 and
  // sy = 1 - 2y/height.
  const ReadoutOrder& order = readout_orders().at(desc.readout.order);
  const double skew = desc.readout.skew;
  delay_at_corner_ = skew * order.start;
  delay_per_x_ = skew * order.along_x / width;
  delay_per_y_ = skew * order.along_y / height;
  const double aspect = static_cast<double>(width) / height;
  const double ds_dx = 2.0 / width, ds_dy = -2.0 / height;
  if (const auto* p = std::get_if<PinholeProjection>(&desc.projection)) {
    const double half_height = std::tan(0.5 * p->fov_degrees * std::numbers::pi / 180.0);
    forward_ = normalize(p->look_at - p->position);
    right_ = normalize(cross(forward_, p->up)) * (half_height * aspect);
    up_ = normalize(cross(right_, forward_)) * half_height;
    inverse_right_squared_ = 1.0 / dot(right_, right_);
    inverse_up_squared_ = 1.0 / dot(up_, up_);
    // direction = forward + right·sx + up·sy
    origin_at_corner_ = p->position;
    direction_at_corner_ = forward_ - right_ + up_;
    direction_per_x_ = right_ * ds_dx;
    direction_per_y_ = up_ * ds_dy;
  } else {
    const auto& o = std::get<OrthographicProjection>(desc.projection);
    pixels_per_unit_ = height / o.height;
    // origin = (center_x + sx·half·aspect, center_y + sy·half, distance), looking down -z
    const double half = 0.5 * o.height;
    origin_at_corner_ = {o.center_x - half * aspect, o.center_y + half, orthographic_start_z};
    origin_per_x_ = {half * aspect * ds_dx, 0, 0};
    origin_per_y_ = {0, half * ds_dy, 0};
    direction_at_corner_ = {0, 0, -1};
  }
}

}  // namespace shutter
