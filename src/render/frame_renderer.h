#pragma once

#include <cstdint>

#include "core/image.h"
#include "core/pass_set.h"
#include "filter/pixel_filter.h"
#include "filter/shutter.h"
#include "render/frame_integrator.h"
#include "render/pixel_motion_field.h"
#include "render/pixel_pass_writer.h"
#include "render/pixel_passes.h"
#include "render/scene_geometry.h"
#include "render/traced_frame.h"
#include "sampling/pattern.h"
#include "scene/camera.h"

namespace shutter {

struct RenderSettings {
  int width = 640;
  int height = 360;
  int samples_per_pixel = 16;
  std::uint64_t seed = 0;
  Shutter shutter = Shutter::from_angle(0);
  PassSet passes;  // written beside the beauty
};

// The `pattern` integrator (docs/design.md, the frame equation): each pixel takes n points of the
// pattern, keyed by (seed, frame, pixel), mapped onto its filter support in space and onto the
// shutter in time, and estimates I = Σ f·w / Σ w. Tiles of 16x16 pixels run in parallel; inside a
// tile rays go to Embree as 4x4-pixel packets at one sample index. A pixel's value depends on
// nothing but its own samples, so frames are bit-identical for any thread count.
class FrameRenderer final : public FrameIntegrator {
 public:
  FrameRenderer(const SceneGeometry& geometry, const Pattern& pattern, const PixelFilter& filter,
                const RenderSettings& settings);

  // Not copied: its pass writer refers to its own settings and camera.
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  RenderedFrame render_frame(std::int64_t frame, FrameStats* stats = nullptr) const override;

  const RenderSettings& settings() const { return settings_; }

 private:
  // One 4x4 block of pixels from (bx, by): its points, traced as one packet per sample index,
  // filtered into the image.
  void render_packet(const TracedFrame& traced, const PixelMotionField* motion, std::int64_t frame,
                     int bx, int by, SamplePoint* lane_points, RenderedFrame& out,
                     TileCounters& counters) const;

  const SceneGeometry& geometry_;
  const Pattern& pattern_;
  const PixelFilter& filter_;
  RenderSettings settings_;
  Camera camera_;
  bool follows_motion_;  // whether each pixel's points follow its motion (--space-time motion)
  PixelPassWriter pass_writer_;
  std::shared_ptr<const std::vector<std::string>> matte_names_;
};

}  // namespace shutter
