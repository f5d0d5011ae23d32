#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"

namespace shutter {

// Where the surface a pixel sees goes in the next frame and came from in the previous one,
// in pixels, +u right and +v up (Nuke's and Blender's image axes): docs/passes.md.
struct MotionVector {
  float forward_u = 0, forward_v = 0;
  float backward_u = 0, backward_v = 0;
};

// One part's share of a pixel: its object id (Part::object_id, 0 for none) and the filter- and
// shutter-weighted fraction of the pixel's samples (or exact area) it covers.
struct PartShare {
  std::uint32_t object = 0;
  float coverage = 0;
};

// The six largest shares of a pixel, largest first (Cryptomatte's suggested depth); unused
// ranks are object 0 with coverage 0.
inline constexpr int matte_ranks = 6;
using MatteRanks = std::array<PartShare, matte_ranks>;

// The depth pass's value where a pixel sees only sky: Blender's, for its Vector Blur node.
inline constexpr float sky_depth = 1e10f;

// The compositing passes of one frame, per pixel in row-major order; each is empty unless it
// was asked for.
struct FramePasses {
  std::vector<MotionVector> vectors;
  std::vector<MatteRanks> mattes;
  std::vector<float> samples;  // samples taken in each pixel
  std::vector<float> depth;    // the nearest surface seen, along the view (sky_depth: none)
  // The matte name of each object id ("wheel0/spokes"), index 0 unused: what the mattes'
  // ids are hashed from.
  std::shared_ptr<const std::vector<std::string>> matte_names;

  bool empty() const {
    return vectors.empty() && mattes.empty() && samples.empty() && depth.empty();
  }
};

// A rendered frame: the beauty image and the passes asked for.
struct RenderedFrame {
  Image beauty;
  FramePasses passes;
};

}  // namespace shutter
