#pragma once

#include <tbb/enumerable_thread_specific.h>

#include "render/adaptive_settings.h"
#include "render/frame_integrator.h"
#include "render/frame_renderer.h"
#include "render/lattice_cache.h"
#include "render/scene_geometry.h"
#include "scene/camera.h"

namespace shutter {

// Refiner A of the `adaptive` integrator: Whitted's recursive refinement as the lecture
// draws it, run on every frame. Each pixel is a square sampled at its corners A–D and centre
// E; where the criteria say the five disagree, the square splits into four whose new corners
// and centres are sampled, down to max_level. Samples sit on a lattice of 2^-(max_level+1)
// pixel, so a corner is shared by every square, pixel and level that touches it and traced
// once per tile (a tile owns a private cache; positions on a tile's border are traced by each
// tile that needs them). Each point also has a time τ, stratified over the shutter by its
// lattice position (CornerLattice). Under an open shutter a point is the integral of its
// instants over a cycle of max_instants slots turned by τ (SlotCycle): two to start with, then
// refined in time as the lecture refines in space, each gap between two instants that differ,
// or over a time when a point of its square found a change to the slot, halved, down to one
// slot (one instant a point in a tile where nothing moves); the spatial criteria then compare
// the points' integrals and the sets of ids they saw (docs/adaptive.md, In space-time).
//
// A pixel's value (docs/adaptive.md), from the points' means: a square that was not split is worth
// ½E + ⅛(A+B+C+D); a split square is the mean of its four; a square at max_level whose
// samples still disagree is cut along the diagonal whose end samples agree best, into two
// triangles each worth the mean of its three corners and E, that is (2P + 2Q + 2E + R + S)/8
// for diagonal P–Q. All three rules are exact for linear images. The filter is the box.
class CornerRefiner final : public FrameIntegrator {
 public:
  CornerRefiner(const SceneGeometry& geometry, const RenderSettings& settings,
                const AdaptiveSettings& adaptive);

  RenderedFrame render_frame(std::int64_t frame, FrameStats* stats = nullptr) const override;

  // The rule integrates each pixel's own square: the box filter of this radius, the only one
  // it takes.
  static constexpr double box_radius = 0.5;

 private:
  const SceneGeometry& geometry_;
  RenderSettings settings_;
  AdaptiveSettings adaptive_;
  Camera camera_;
  // A thread's lattice cache, kept from frame to frame so that its stores grow once a run.
  mutable tbb::enumerable_thread_specific<LatticeCache> caches_;
};

}  // namespace shutter
