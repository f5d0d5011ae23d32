#pragma once

#include "render/frame_renderer.h"

namespace shutter {

// `--integrator vector-blur`: what a compositor does with a sharp render. A frame rendered at
// the instant in the middle of the shutter (--spp points of --pattern over each pixel's
// filter, with the vectors, depth and mattes its motion is read from) is blurred along its
// straight-line motion vectors over the open interval (render/straight_line_blur.h). Box
// shutters and global readouts only: the blur spreads each pixel evenly over one interval for
// the whole film.
class VectorBlurIntegrator final : public FrameIntegrator {
 public:
  VectorBlurIntegrator(const SceneGeometry& geometry, const Pattern& pattern,
                       const PixelFilter& filter, const RenderSettings& settings);

  RenderedFrame render_frame(std::int64_t frame, FrameStats* stats = nullptr) const override;

  // Why it cannot render with this shutter and camera ("" when it can).
  static std::string unsupported(const Scene& scene, const Shutter& shutter);

 private:
  FrameRenderer sharp_;
  double half_exposure_;  // frame intervals
  PassSet asked_;
};

}  // namespace shutter
