#pragma once

namespace shutter {

// How far a pixel's content moves during the shutter, in widths of the pixel's sample domain
// (its filter support): the slowest and the fastest of the parts that can be in it. Both 0
// where nothing moves; far apart where a still edge and a moving one share the pixel (a spoke
// passing the rim). What space-time sampling shapes its strata to (sampling/space_time.h).
struct PixelMotion {
  double slowest = 0, fastest = 0;
  // |cos| and |sin| of the fastest part's direction on the film: how its edges, taken as
  // across its motion (a spoke's sides, a picket's), cut strata in x and in y. Their mean
  // over all directions, 2/π each, where it is not known.
  double heading_x = 0.6366197723675814, heading_y = 0.6366197723675814;
  // Whether the heading is the fastest part's own rather than that mean.
  bool heading_known = false;
  // What the fastest part is made of, across its motion, in sample-domain widths: bars this
  // wide repeating this far apart (a fence's pickets, spokes near a hub), 0 for one bar. By
  // default the moving-bar model's one bar two widths wide (sampling/moving_bar.h).
  double bar_width = 2, bar_period = 0;
  bool still() const { return fastest == 0; }
  constexpr bool operator==(const PixelMotion&) const = default;
  // Parts moving at speeds this far apart want different strata: no one shape fits both.
  bool mixed() const { return slowest < 0.5 * fastest; }  // false for a still pixel
};

}  // namespace shutter
