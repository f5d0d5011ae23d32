#include "sampling/padded_pattern.h"

#include <vector>

namespace shutter {

namespace {

// The stream of a pixel's key that its times draw from, independent of whatever the spatial
// pattern drew.
constexpr std::uint64_t time_stream = 0x9add;

}  // namespace

std::size_t PaddedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  std::size_t placed = 0;
  generate_pixels({&key, 1}, out, {&placed, 1});
  return placed;
}

void PaddedPattern::generate_pixels(std::span<const std::uint64_t> keys, std::span<SamplePoint> out,
                                    std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  const std::size_t n = out.size() / keys.size();
  spatial_->generate_pixels(keys, out, placed);
  // Every pixel's n + 1 draws of its time stream in one vectorised loop, where a call per
  // pixel spent more on starting the loop than on drawing: a place within its slab per point,
  // then the choice of the slabs' order. A pixel whose spatial pattern placed m < n points
  // uses the first m + 1, and the stream past them supplies the order's rare rejected fields.
  thread_local std::vector<std::uint64_t> draws;  // no allocation per packet
  draws.resize(keys.size() * (n + 1));
  SplitMix64::fill_each(keys, n + 1, draws.data(), time_stream);
  shuffles_.strata_each(
      draws.data(), placed, n,
      [&](std::size_t p) {
        SplitMix64 rng(keys[p], time_stream);
        rng.discard(placed[p] + 1);
        return rng;
      },
      &out.data()->t, sizeof(SamplePoint) / sizeof(double));
}

}  // namespace shutter
