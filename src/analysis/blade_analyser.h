#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/image.h"

namespace shutter {

struct Scene;
class Shutter;

// Where the straight blades (spokes) of a turning wheel cross each row of a frame, predicted
// in closed form and measured on a render: the propeller effect of a rolling shutter.
//
// Row y (film pixels, its middle) is exposed in the middle of its own interval,
// t(y) = (frame + open + delay(y) + (close − open)/2) · T, with delay(y) the readout's (the
// skew times y/H for top-to-bottom). Blade k's centre line then lies at angle
// θ(t(y)) + 2πk/n from the wheel's centre, θ the wheel's angle, and crosses the row where the
// film image of that line does. Each row sees the blades at its own instant, so straight
// blades image as the curve of those crossings: bent, and in pieces where a blade leaves a
// row's reach while the readout runs.
struct BladeCrossing {
  int row;           // pixel row
  int blade;         // 0 .. spokes − 1
  double predicted;  // x of the centre line's crossing, pixels
  double measured;   // x of the row's blade coverage centroid near it, pixels
};

struct BladeAnalysis {
  std::vector<BladeCrossing> crossings;
  double rms_deviation = 0, max_deviation = 0;  // |measured − predicted|, pixels
};

// Predicts and measures the blades of wheel `index` of `scene` (seen by its camera at the
// frame's resolution, through `shutter` and the scene's readout) in `frame`, frame number
// `number`. Only rows whose crossing is clean count: the whole chord of the blade's width
// inside the row, clear of the hub, the blade's tip and every other blade, and not running
// along the row. InputError for a column readout, whose instant varies along a row.
BladeAnalysis analyse_blades(const Image& frame, std::int64_t number, const Scene& scene,
                             std::size_t index, const Shutter& shutter);

}  // namespace shutter
