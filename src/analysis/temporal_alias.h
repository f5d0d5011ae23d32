#pragma once

namespace shutter {

// The wagon-wheel effect. A wheel with k spokes turning ω revolutions per second shows a
// pattern that repeats k·ω times a second; filmed at F frames per second, that frequency
// aliases to f_a = kω − F·round(kω / F), which looks like a wheel turning ω_a = f_a / k
// (negative: backwards). It stands still at kω = nF and is faithful only below ω = F / 2k.
double apparent_wheel_speed(double speed, int spokes, double fps);

// A pattern of period P moving v per frame (same units) seems to move P·(v/P − round(v/P)).
double apparent_pattern_shift(double period, double shift_per_frame);

}  // namespace shutter
