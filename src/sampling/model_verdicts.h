#pragma once

#include <tbb/concurrent_unordered_map.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sampling/moving_bar.h"
#include "sampling/pattern.h"
#include "sampling/pixel_motion.h"
#include "sampling/precomputed_sets.h"
#include "sampling/trial_points.h"

namespace shutter {

// Which of several ways to sample a moving pixel the moving-bar model (sampling/moving_bar.h)
// finds the most accurate for n points moving as the pixel's fastest part does: its speed,
// heading, bars' width and their spacing, each rounded to a model value (a model cell). A
// verdict is measured when a pixel first asks for its cell, on fixed trials shared by all the
// candidates, then kept, so the choice is the same whatever asked before and on whichever
// thread. One instance judges one list of candidates.
class ModelVerdicts {
 public:
  // The candidates outlive the verdicts; the first listed wins where the model finds equals.
  explicit ModelVerdicts(std::vector<const Pattern*> candidates);

  // The index of the candidate the model finds the most accurate.
  std::size_t best(std::size_t n, const PixelMotion& motion) const;
  // The bar of the model cell `motion` falls in, and the trials of it a verdict judges at
  // most: what the verdict is measured on. As many at every n: a trial's error is already
  // averaged over its n points, but how much the candidates' errors differ from one trial to
  // the next does not shrink with n, and at a thousand points fewer trials reversed verdicts
  // that many more confirm (docs/sampling.md).
  static MovingBar model_bar(const PixelMotion& motion);
  static constexpr int model_trials = 512;

 private:
  // On the bar's trials, from their draws (TrialDraw).
  std::size_t measure(std::size_t n, const MovingBar& bar, std::span<const TrialDraw> draws) const;
  static std::uint64_t next_id();

  std::vector<const Pattern*> candidates_;
  std::uint64_t id_;  // distinct for every instance of the process
  // Per n, each candidate's points for every trial: they do not depend on the cell, so the
  // cells of one n draw them once (a candidate that follows the motion, or an n whose trials
  // hold more than 2^16 points, draws its own per round; its TrialPoints stay empty).
  PrecomputedSets<TrialPoints> trial_points_;
  // Filled once per cell and read for every packet: a map whose reads write nothing shared (a
  // reader-writer lock's count would move between the cores at every packet).
  mutable tbb::concurrent_unordered_map<std::uint64_t, std::size_t> verdicts_;
};

}  // namespace shutter
