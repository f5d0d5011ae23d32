#pragma once

#include "render/frame_renderer.h"

namespace shutter {

// The settings of the sharp frame an image-space method starts from: `settings` with the
// shutter closed to the instant in the middle of its open interval, and vectors, depth and the
// mattes (whose coverage says how much of each pixel its vectors stand for: render/pass_motion.h)
// rendered beside whatever passes were asked for.
inline RenderSettings sharp_instant(RenderSettings settings) {
  const double middle = 0.5 * (settings.shutter.open() + settings.shutter.close());
  settings.shutter = Shutter(middle, middle);
  settings.passes.vectors = true;
  settings.passes.depth = true;
  settings.passes.cryptomatte = true;
  return settings;
}

// Drops the passes that were rendered for the method's own use and not asked for.
inline void keep_asked_passes(const PassSet& asked, FramePasses& passes) {
  if (!asked.vectors) passes.vectors.clear();
  if (!asked.depth) passes.depth.clear();
  if (!asked.cryptomatte) {
    passes.mattes.clear();
    passes.matte_names.reset();
  }
}

}  // namespace shutter
