#pragma once

#include <cstdint>

namespace shutter {

// SplitMix64's finaliser: a bijective mixer whose every output bit depends on every input bit.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

constexpr std::uint64_t hash_combine(std::uint64_t seed, std::uint64_t value) {
  return mix64(seed ^ (value + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2)));
}

// The key of one pixel's sample stream in one frame. Everything random in a frame derives
// from it, which is what makes frames independent of thread count and frame-range split.
constexpr std::uint64_t pixel_key(std::uint64_t seed, std::int64_t frame, int x, int y) {
  std::uint64_t h = mix64(seed + 0x632be59bd9b4e019ULL);
  h = hash_combine(h, static_cast<std::uint64_t>(frame));
  h = hash_combine(h, static_cast<std::uint32_t>(x));
  return hash_combine(h, static_cast<std::uint32_t>(y));
}

}  // namespace shutter
