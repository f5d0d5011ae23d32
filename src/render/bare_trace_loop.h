#pragma once

#include <cstdint>

#include "render/frame_renderer.h"
#include "render/scene_geometry.h"
#include "sampling/pattern.h"

namespace shutter {

// The limit the renderer is measured against (docs/performance.md): the very rays a FrameRenderer
// traces for one frame (same pattern, keys, shutter, packet layout of 4x4 pixels at one
// sample index, rtcIntersect16 with the coherent flag), prepared in memory beforehand and
// then only intersected, with nothing else in the timed loop.
struct BareTraceResult {
  std::uint64_t rays = 0;
  double seconds = 0;  // the intersection loop alone
  double rays_per_second() const { return seconds > 0 ? rays / seconds : 0; }
};

BareTraceResult time_bare_trace_loop(const SceneGeometry& geometry, const Pattern& pattern,
                                     double filter_radius, const RenderSettings& settings,
                                     std::int64_t frame);

}  // namespace shutter
