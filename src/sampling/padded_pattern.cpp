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
  for (std::size_t p = 0; p < keys.size(); ++p) {
    const std::size_t m = placed[p];
    const std::uint64_t* own = draws.data() + p * (n + 1);
    SplitMix64 rng(keys[p], time_stream);
    rng.discard(m + 1);
    shuffles_.strata(own[m], {own, m}, 0, rng, &(out.data() + p * n)->t,
                     sizeof(SamplePoint) / sizeof(double));
  }
}

}  // namespace shutter
