#pragma once

#include <mutex>
#include <optional>

#include "filter/pixel_filter.h"
#include "render/frame_renderer.h"

namespace shutter {

// `--integrator taa`: temporal anti-aliasing as games run it. Each frame renders --spp samples
// a pixel at the instant in the middle of the shutter, every pixel at the same sub-pixel
// offsets: the next points of the Halton (2, 3) sequence, eight frames to a cycle of offsets.
// The frame is blended into the history of the frames before it (render/taa_resolve.h), and
// the history is what the frame shows. No motion blur: TAA anti-aliases; what it shows of
// motion is what its history smears.
//
// A frame depends on every frame before it, so that the same frame is the same whatever
// range it was rendered in: the history starts at the scene's frame 0, and a run of
// --frames A-B first renders frames 0 to A−1 without writing them (a Slurm shard or a
// --resume does the same). In order, each frame costs one frame: the last frame's history is
// kept for the next.
class TaaIntegrator final : public FrameIntegrator {
 public:
  TaaIntegrator(const SceneGeometry& geometry, const RenderSettings& settings, double blend);

  RenderedFrame render_frame(std::int64_t frame, FrameStats* stats = nullptr) const override;

  static std::string unsupported(const Scene& scene);

 private:
  // Frame `frame` from the one before it (history: its output; empty for frame 0).
  RenderedFrame step(std::int64_t frame, const Image& history, FrameStats& stats) const;

  const SceneGeometry& geometry_;
  RenderSettings current_;  // the jittered instant of each frame
  double blend_;
  std::unique_ptr<PixelFilter> box_;  // each sample counts in its own pixel alone
  PassSet asked_;
  struct Kept {
    std::int64_t frame;
    RenderedFrame output;
  };
  mutable std::mutex kept_lock_;
  mutable std::optional<Kept> kept_;
};

}  // namespace shutter
