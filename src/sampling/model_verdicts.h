#pragma once

#include <tbb/concurrent_unordered_map.h>

#include <cstddef>
#include <cstdint>

#include "sampling/moving_bar.h"
#include "sampling/pattern.h"
#include "sampling/pixel_motion.h"

namespace shutter {

// Which of two ways to sample a moving pixel the moving-bar model (sampling/moving_bar.h) finds
// the more accurate for n points moving as the pixel's fastest part does: its speed, heading,
// bars' width and their spacing, each rounded to a model value (a model cell). A verdict is
// measured when a pixel first asks for its cell, on fixed trials, then kept, so the choice is
// the same whatever asked before and on whichever thread. One instance judges one pair.
class ModelVerdicts {
 public:
  // Whether `first` is at least as accurate as `second`.
  bool first_wins(const Pattern& first, const Pattern& second, std::size_t n,
                  const PixelMotion& motion) const;
  // The bar of the model cell `motion` falls in: what the verdict is measured on.
  static MovingBar model_bar(const PixelMotion& motion);

 private:
  // Filled once per cell and read for every packet: a map whose reads write nothing shared (a
  // reader-writer lock's count would move between the cores at every packet).
  mutable tbb::concurrent_unordered_map<std::uint64_t, bool> verdicts_;
};

}  // namespace shutter
