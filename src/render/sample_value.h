#pragma once

#include <cstdint>

#include "core/color.h"
#include "core/vec3.h"

namespace shutter {

// What one sample sees: its colour, plus what the adaptive refiner compares between samples
// (docs/adaptive.md). object is 0 for the background.
struct SampleValue {
  Color color;
  std::uint32_t object = 0;
  std::uint32_t signature = 0;   // spoke index, picket index or checker parity
  std::uint32_t trace_hash = 0;  // object and signature combined
};

// Where and when a sample hit a surface (world space, seconds): what the vector and depth
// passes follow from.
struct SampleHit {
  Vec3 point;
  double time;
};

}  // namespace shutter
