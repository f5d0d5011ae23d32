#pragma once

#include <cstddef>
#include <vector>

#include "core/point2.h"
#include "core/rendered_frame.h"

namespace shutter {

// The motion that the image-space methods (vector blur, TAA) read from a rendered frame's
// `vectors`, `depth` and Cryptomatte passes: per pixel, on the film with +y down. A pass's
// vectors are coverage-weighted, the sky adding none, so a pixel a thin spoke covers a third
// of would move at a third of the spoke's speed: each vector is divided by the share of its
// pixel that surfaces cover (the sum of its matte ranks). Each pixel then takes the motion of
// the nearest surface in its 3x3 block (Karis 2014's dilation; among surfaces at one depth,
// the fastest), so that the sky's pixels at a moving edge move with it. Vectors longer than
// eight film sizes are cut to that length, and NaN ones count as still.
class PassMotion {
 public:
  // From the passes of a width x height frame; they must hold vectors, depth and mattes.
  PassMotion(const FramePasses& passes, int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // Film pixels per frame interval: the central difference (forward − backward) / 2, the
  // straight line through where the surface was and will be.
  Point2 velocity(int x, int y) const;
  // Where the surface was a frame interval earlier, relative to the pixel.
  Point2 backward(int x, int y) const;
  // The nearest surface's depth in the pixel's block (sky_depth where there is none).
  float depth(int x, int y) const { return depth_[index(x, y)]; }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

  int width_, height_;
  std::vector<MotionVector> vectors_;  // dilated
  std::vector<float> depth_;           // dilated
};

}  // namespace shutter
