#pragma once

#include <vector>

#include "core/scratch_pool.h"
#include "filter/pixel_filter.h"
#include "render/adaptive_settings.h"
#include "render/frame_integrator.h"
#include "render/frame_renderer.h"
#include "render/pixel_pass_writer.h"
#include "render/scene_geometry.h"
#include "sampling/pattern.h"
#include "scene/camera.h"

namespace shutter {

// A frame's working memory: the pixels' running estimates and each thread's tile buffers.
struct ProgressiveScratch;

// Refiner B of the `adaptive` integrator: every pixel takes the first initial_spp points of
// its own progressive pattern (the pattern integrator's mapping onto filter support and
// shutter); where the criteria see the initial samples disagree within two pixels of it, it
// takes the next points of the same sequence, doubling its count each round, up to max_spp,
// or until the variance criterion (when on) finds its standard error small enough. No
// sample is dropped or taken twice. Needs a progressive pattern: every prefix of its set must
// be a good set.
class ProgressiveRefiner final : public FrameIntegrator {
 public:
  // Throws InputError when the pattern is not progressive.
  ProgressiveRefiner(const SceneGeometry& geometry, const Pattern& pattern,
                     const PixelFilter& filter, const RenderSettings& settings,
                     const AdaptiveSettings& adaptive);
  ~ProgressiveRefiner() override;

  RenderedFrame render_frame(std::int64_t frame, FrameStats* stats = nullptr) const override;

  // What the per-frame work reads: the refiner's configuration.
  struct Config {
    const SceneGeometry& geometry;
    const Pattern& pattern;
    const PixelFilter& filter;
    RenderSettings settings;
    AdaptiveSettings adaptive;
  };

 private:
  Config config_;
  Camera camera_;
  PixelPassWriter pass_writer_;
  // A frame's working memory, one per frame in flight: allocated afresh, it costs a page
  // fault per 4 KiB, a good part of a frame at low sample counts.
  mutable ScratchPool<ProgressiveScratch> scratch_;
};

}  // namespace shutter
