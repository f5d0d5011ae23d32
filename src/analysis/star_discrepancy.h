#pragma once

#include <span>

#include "sampling/sample_point.h"

namespace shutter {

// The exact star discrepancy of a 2D point set in [0,1)²: the largest difference, over boxes
// [0,a)×[0,b), between the fraction of points inside and the box's area. O(n²) time, so meant
// for sets of up to a few thousand points.
double star_discrepancy_2d(std::span<const SamplePoint> points);

}  // namespace shutter
