#pragma once

#include <cstdint>

#include "core/image.h"
#include "filter/pixel_filter.h"
#include "filter/shutter.h"
#include "render/scene_geometry.h"
#include "sampling/pattern.h"
#include "scene/camera.h"

namespace shutter {

struct RenderSettings {
  int width = 640;
  int height = 360;
  int samples_per_pixel = 16;
  std::uint64_t seed = 0;
  Shutter shutter = Shutter::from_angle(0);
};

struct FrameStats {
  std::uint64_t samples = 0;      // rays traced
  double seconds = 0;             // wall time, scene build included
  double build_seconds = 0;       // the frame's Embree scene
  double tile_seconds = 0;        // thread time in tiles, summed over threads
  double pattern_seconds = 0;     // of which generating pattern points
  std::uint64_t short_pixels = 0;  // pixels whose pattern placed fewer points than asked
};

// The `pattern` integrator of DESIGN §4: each pixel takes n points of the pattern, keyed by
// (seed, frame, pixel), mapped onto its filter support in space and onto the shutter in time,
// and estimates I = Σ f·w / Σ w. Tiles of 16x16 pixels run in parallel; inside a tile rays go
// to Embree as 4x4-pixel packets at one sample index. A pixel's value depends on nothing but
// its own samples, so frames are bit-identical for any thread count.
class FrameRenderer {
 public:
  FrameRenderer(const SceneGeometry& geometry, const Pattern& pattern, const PixelFilter& filter,
                const RenderSettings& settings);

  Image render(std::int64_t frame, FrameStats* stats = nullptr) const;

  const RenderSettings& settings() const { return settings_; }

 private:
  const SceneGeometry& geometry_;
  const Pattern& pattern_;
  const PixelFilter& filter_;
  RenderSettings settings_;
  Camera camera_;
};

}  // namespace shutter
