#pragma once

#include <cstdint>
#include <string>

#include "core/image.h"
#include "filter/pixel_filter.h"
#include "filter/shutter.h"
#include "render/frame_integrator.h"
#include "scene/scene.h"

namespace shutter {

// The `exact` integrator of DESIGN §4, the reference of every error figure: for each pixel,
// the exact area of every flat part inside the pixel's box-filter square (disk–box areas for
// hubs and rims, clipped convex polygons for spokes and pickets), integrated over the shutter,
// weighted by its shape, by adaptive Simpson quadrature to `tolerance` per moving part.
// Parts never overlap, so a pixel is the background plus Σ (colour − background) · coverage.
//
// It does wheels and fences under the orthographic camera and fences (polygons) under the
// pinhole camera, with a box filter of any radius. Anything else is refused, with the reason.
class ExactRenderer final : public FrameIntegrator {
 public:
  ExactRenderer(const Scene& scene, int width, int height, const Shutter& shutter,
                const PixelFilter& filter, double tolerance = 1e-5);

  Image render(std::int64_t frame, FrameStats* stats = nullptr) const override;

  // Why the scene or options cannot be rendered exactly, or "" if they can.
  static std::string unsupported(const Scene& scene, const PixelFilter& filter);

 private:
  const Scene& scene_;
  int width_, height_;
  Shutter shutter_;
  double radius_;  // of the box filter, in pixels
  double tolerance_;
};

}  // namespace shutter
