#pragma once

#include <string>

#include "render/refinement_criteria.h"

namespace shutter {

// The `adaptive` integrator's settings, for both of its refiners (render/integrator_registry.h
// lists them: corners, Whitted's recursive corner-and-centre refinement on a lattice, and
// progressive, more points of the pixel's own progressive pattern where needed).
struct AdaptiveSettings {
  std::string refiner = "corners";
  RefinementCriteria criteria;
  // corners: squares of 2^-max_level pixels at the deepest; every pixel is subdivided to
  // min_level in the initial phase; jitter_initial moves the initial samples off the lattice.
  int max_level = 3;
  int min_level = 0;
  bool jitter_initial = false;
  // corners: the slots of each lattice point's cycle over the shutter, and so the most instants
  // it takes; it starts with two (one under an instantaneous shutter, or in a tile where
  // nothing moves) and halves the gaps between them where what it or its square's points see
  // changes. 1 is the lecture's refiner: one instant a point. 32 keeps its flicker under motion
  // blur below uniform Sobol' sampling's at 64 points a pixel (docs/adaptive.md).
  int max_instants = 32;
  // progressive: points per pixel in the initial phase, and at most.
  int initial_spp = 4;
  int max_spp = 64;
  bool record_map = false;  // fill FrameStats::refinement_map
};

inline constexpr int max_refinement_level = 6;

}  // namespace shutter
