#pragma once

#include <mutex>
#include <vector>

#include "filter/pixel_filter.h"
#include "render/adaptive_settings.h"
#include "render/frame_integrator.h"
#include "render/frame_renderer.h"
#include "render/scene_geometry.h"
#include "sampling/pattern.h"
#include "scene/camera.h"

namespace shutter {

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

  Image render(std::int64_t frame, FrameStats* stats = nullptr) const override;

 private:
  const SceneGeometry& geometry_;
  const Pattern& pattern_;
  const PixelFilter& filter_;
  RenderSettings settings_;
  AdaptiveSettings adaptive_;
  Camera camera_;
  struct PixelState;
  mutable std::mutex frame_state_mutex_;  // one frame at a time uses frame_state_
  mutable std::vector<PixelState> frame_state_;
};

}  // namespace shutter
