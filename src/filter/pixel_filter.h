#pragma once

namespace shutter {

// The spatial anti-aliasing filter h of DESIGN §1. Each pixel's pattern is mapped onto the
// filter's support square around the pixel centre (per-pixel supports, so pixels never write
// to each other and tiles stay independent), and each sample is weighted by h.
class PixelFilter {
 public:
  virtual ~PixelFilter() = default;
  virtual double radius() const = 0;
  // h at offset (dx, dy) from the pixel centre, in pixels; 0 beyond the radius.
  virtual double weight(double dx, double dy) const = 0;
};

// The unit pixel square (radius 0.5): the lecture's "simple variant", a plain average.
class BoxFilter final : public PixelFilter {
 public:
  explicit BoxFilter(double radius = 0.5) : radius_(radius) {}
  double radius() const override { return radius_; }
  double weight(double dx, double dy) const override {
    return (dx >= -radius_ && dx < radius_ && dy >= -radius_ && dy < radius_) ? 1.0 : 0.0;
  }

 private:
  double radius_;
};

}  // namespace shutter
