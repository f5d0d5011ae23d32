#pragma once

#include <cstdint>

namespace shutter {

// Bounds that keep a hostile scene file from asking for unbounded memory or time. World
// coordinates beyond a million units lose the float precision Embree works in.
inline constexpr double world_limit = 1e6;
inline constexpr std::int64_t max_dimension = 8192;
inline constexpr std::int64_t max_frames = 1'000'000;
inline constexpr std::size_t max_objects = 64;

}  // namespace shutter
