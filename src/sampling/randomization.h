#pragma once

#include <cstdint>
#include <span>

#include "sampling/sample_point.h"

namespace shutter {

// How a construction's set is made different in every pixel (docs/sampling.md): the one
// choice every designed and deterministic pattern takes, and `--raw` turns off.
enum class Randomization {
  None,            // the construction itself: for tests and pictures of the raw set
  ToroidalShift,   // Cranley–Patterson: add one random vector per pixel, modulo 1
  OwenScrambling,  // nested random digit permutations, which keep a net's structure
};

// Writes every point of `in` plus a random vector derived from key, wrapped around the unit
// torus, to `out` (at least as long as `in`, and not overlapping it). It keeps a set's spacing and
// its spectrum but not its alignment to elementary intervals.
void toroidal_shift(std::uint64_t key, int dims, std::span<const SamplePoint> in,
                    std::span<SamplePoint> out);

}  // namespace shutter
