#pragma once

#include <cstdint>
#include <span>

#include "core/image.h"
#include "core/rendered_frame.h"

namespace shutter {

struct FrameStats {
  std::uint64_t samples = 0;       // rays traced (0 for the exact integrator)
  double seconds = 0;              // wall time, scene build included
  double build_seconds = 0;        // the frame's Embree scene
  double tile_seconds = 0;         // thread time in tiles, summed over threads
  double pattern_seconds = 0;      // of which generating pattern points
  std::uint64_t short_pixels = 0;  // pixels whose pattern placed fewer points than asked
  // Adaptive integrators: the samples a full refinement would take (the lecture's "19 of 41"
  // is samples = 19 of possible_samples = 41), and, when asked for, the refinement map: per
  // pixel, how deep refinement went as a fraction of the deepest it could.
  std::uint64_t possible_samples = 0;
  Image refinement_map;
};

// Something that turns a frame number into a frame: the integrators of
// render/integrator_registry.h. The passes it renders beside the beauty are chosen when it is
// made (IntegratorSetup::passes).
class FrameIntegrator {
 public:
  virtual ~FrameIntegrator() = default;
  virtual RenderedFrame render_frame(std::int64_t frame, FrameStats* stats = nullptr) const = 0;
  // The beauty alone.
  Image render(std::int64_t frame, FrameStats* stats = nullptr) const {
    return render_frame(frame, stats).beauty;
  }
  // Throws InputError for the first of `frames` that render() would refuse, so that a run
  // refuses before it writes anything. Integrators that render every frame they are made for
  // keep this.
  virtual void check_frames(std::span<const std::int64_t> /*frames*/) const {}
};

}  // namespace shutter
