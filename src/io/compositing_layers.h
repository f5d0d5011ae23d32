#pragma once

#include "core/rendered_frame.h"
#include "io/exr_encoding.h"

namespace shutter {

// A rendered frame as the channels and header of a multi-layer EXR, named as compositors read
// them (docs/passes.md): the beauty as R, G, B; vectors as forward.u/v and backward.u/v
// (Nuke's layers) and again as Blender's four-channel Vector.X/Y/Z/W, since Blender 3.4
// reads no two-channel layer; mattes as Cryptomatte 1.1.0's CryptoObject00-02 with their
// header metadata; sample counts as samples.count; depth as depth.Z.
LayeredPixels compositing_layers(const RenderedFrame& frame);

}  // namespace shutter
