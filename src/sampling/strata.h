#pragma once

#include <cstddef>

namespace shutter {

// How n samples are split into an nx × ny × nt grid of strata (nt = 1 in 2D).
struct Strata {
  std::size_t nx = 1, ny = 1, nt = 1;
  std::size_t count() const { return nx * ny * nt; }
};

// The factorisation of n into `dims` factors that is closest to a cube (the smallest ratio of
// largest to smallest factor); ties go to nx == ny, then to more spatial strata. So 16 samples
// in 3D are 2 × 2 × 4 and 64 are 4 × 4 × 4. A prime n degenerates to n × 1 × 1: callers that
// care should ask for a count with factors.
Strata balanced_strata(std::size_t n, int dims);

}  // namespace shutter
