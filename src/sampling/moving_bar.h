#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "sampling/pattern.h"

namespace shutter {

// A model of one pixel whose content moves, for the speed axis of `shutter convergence` and
// for choosing between joint and padded points (motion_shaped_pattern.h): a bar `width`
// sample-domain widths wide crossing the domain at `speed` widths per shutter interval,
// perpendicular to its edges (a spoke in front of its wheel's centre, a picket), repeated every
// `period` widths along its motion where that is not 0 (a fence's pickets). Each trial draws
// where the bar starts and the angle of its motion, within [angle_min, angle_max] of the x axis
// turned into any quadrant, so that an estimate's error is averaged over what a pixel can see;
// its exact value is a 1D integral. Where the spreads are not 0, each trial also draws its own
// bar about this one, log-uniformly within half a spread (in octaves) either side: its width,
// its ratio of period to width (both by size_spread), and its speed, or for repeated bars its
// ratio of speed to period (by speed_spread). The model then judges a range of motions, not
// one.
struct MovingBar {
  double speed = 0;
  double width = 2;
  double period = 0;
  double angle_min = 0, angle_max = std::numbers::pi / 2;  // by default any angle
  double size_spread = 0, speed_spread = 0;
};

// One trial's bar, drawn from `key`, and its exact value over the unit cube.
struct BarTrial {
  MovingBar bar;                // its own speed, width and period, without a spread
  double cos_angle, sin_angle;  // the edges' normal
  double start;                 // where along the normal the bar's near edge starts
  double exact;
};
BarTrial draw_bar(const MovingBar& bar, std::uint64_t key);

// What a trial draws from its key, before its bar's sizes and speed scale it: the same for every
// bar with the same angle range and spreads that repeats or does not, so that a judge of many
// such bars can draw it once.
struct TrialDraw {
  double cos_angle, sin_angle;
  // The factors that make the trial's own bar: 2^(spread·(u − ½)), 1 without spreads.
  double width_scale = 1, shape_scale = 1, speed_scale = 1;
  double start;  // in [0, 1): where in its range the bar starts
};
TrialDraw draw_trial(const MovingBar& bar, std::uint64_t key);
BarTrial draw_bar(const MovingBar& bar, const TrialDraw& draw);
// The draws of trials `first` to first + count - 1 of the fixed sequence every judgement uses.
std::vector<TrialDraw> draw_trials(const MovingBar& bar, int count, int first = 0);
// The bar's trials from draws made before.
std::vector<BarTrial> draw_bars(const MovingBar& bar, std::span<const TrialDraw> draws);
// How the bar moves, as the renderer would tell a pattern (Pattern::generate_moving_pixels).
PixelMotion bar_motion(const BarTrial& trial);
// How many of the samples see the trial's bar.
std::size_t points_seeing(const BarTrial& trial, std::span<const SamplePoint> points);

// The MSE of the n-point estimate over `trials` pixels, each the pattern's points for a pixel
// moving with the bar (Pattern::generate_moving_pixels). Deterministic: the trials' keys are
// fixed.
double moving_bar_mse(const Pattern& pattern, const MovingBar& bar, std::size_t n, int trials);
// Trials `first` to first + count - 1 of the fixed sequence that every judgement uses, drawn
// once to judge several patterns on the same bars.
std::vector<BarTrial> draw_bars(const MovingBar& bar, int count, int first = 0);
double moving_bar_mse(const Pattern& pattern, std::span<const BarTrial> trials, std::size_t n);
// Each trial's squared error, trials[i] being the pixel numbered first + i.
std::vector<double> moving_bar_squared_errors(const Pattern& pattern,
                                              std::span<const BarTrial> trials, std::size_t n,
                                              std::size_t first = 0);

// The points of pixels `first` to first + count - 1 of the fixed sequence each judgement draws
// its points for, n to a pixel, from a pattern whose points do not follow the motion
// (!PatternTraits::follows_motion), as a packet's pixels come (Pattern::generate_pixels).
void fixed_pixel_points(const Pattern& pattern, std::size_t n, std::size_t first, std::size_t count,
                        std::span<SamplePoint> out, std::span<std::size_t> placed);

// A trial's squared error, from how many of the points its pixel placed see the bar.
inline double trial_squared_error(double seen, std::size_t placed, double exact) {
  const double error = seen / static_cast<double>(placed > 0 ? placed : 1) - exact;
  return error * error;
}

}  // namespace shutter
