#pragma once

#include "core/image.h"
#include "render/pass_motion.h"

namespace shutter {

// Post-process motion blur of a sharp frame along its motion vectors, as a compositor does it:
// every surface is assumed to move along the straight line of its vector, at constant speed,
// through where the sharp frame shows it at the middle of the shutter (docs/alternatives.md).
//
// Each output pixel averages what lies over its centre x at instants s spread evenly over the
// shutter (s in [-1, 1], the sharp frame at 0): the surface seen at q arrives at
// q + h(q)·s, with h = velocity × half_exposure, so the pixel looks for the q that solves
// q + h(q)·s = x by fixed-point iteration (Yang et al. 2011's inverse reprojection) from two
// starts: x − h(x)·s (what moves as the pixel's own surface does) and x − h_max·s (what moves
// as the fastest surface around it, the tile-max velocity of McGuire et al. 2012); the
// pixel's own surface counts too while it has not left the pixel's centre. Of the surfaces
// found, the nearest wins; with none, the pixel was uncovered by a surface moving away and
// shows the farthest surface the searches passed: the sharp frame never saw what lay behind.
// Colours are interpolated bilinearly, so a whole frame translating uniformly is blurred
// exactly as the sharp frame's pixels allow.
//
// half_exposure: half the shutter's open interval, in frame intervals. Pixels run in parallel
// and each depends only on the inputs: the result is the same for any thread count.
Image straight_line_blur(const Image& sharp, const PassMotion& motion, double half_exposure);

}  // namespace shutter
