#pragma once

#include "core/image.h"
#include "render/pass_motion.h"

namespace shutter {

// One step of temporal anti-aliasing as real-time renderers run it (Karis 2014; Yang, Liu and
// Salvi 2020 survey the variants): the new history is blend × current + (1 − blend) × the old
// history reprojected to this frame, where `current` holds one jittered sample a pixel.
// Choices, each the common one (docs/alternatives.md):
// - reprojection follows each pixel's backward vector, dilated to the nearest surface around it
//   (PassMotion), and reads the old history bilinearly: cheap, and the source of TAA's softness;
// - the reprojected history is clamped, in YCoCg, to the box of the current frame's 3x3
//   neighbourhood, which rejects most stale history (ghosting) where something was uncovered;
// - a pixel whose history lies off the film, or a first frame (an empty history), takes the
//   current sample alone.
// Pixels run in parallel and each depends only on the inputs.
Image taa_resolve(const Image& current, const Image& history, const PassMotion& motion,
                  double blend);

}  // namespace shutter
