#include "sampling/padded_pattern.h"

#include <vector>

namespace shutter {

namespace {

// The stream of a pixel's key that its times draw from, independent of whatever the spatial
// pattern drew.
constexpr std::uint64_t time_stream = 0x9add;

}  // namespace

void PaddedPattern::pad_times(const std::uint64_t* draws, SplitMix64& rng,
                              std::span<SamplePoint> out) const {
  const std::size_t n = out.size();
  shuffles_.strata(draws[n], {draws, n}, 0, rng, &out.data()->t,
                   sizeof(SamplePoint) / sizeof(double));
}

std::size_t PaddedPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t placed = spatial_->generate(key, out);
  SplitMix64 rng(key, time_stream);
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  draws.resize(placed + 1);
  rng.fill(draws);
  pad_times(draws.data(), rng, out.first(placed));
  return placed;
}

void PaddedPattern::generate_pixels(std::span<const std::uint64_t> keys, std::span<SamplePoint> out,
                                    std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  const std::size_t n = out.size() / keys.size();
  spatial_->generate_pixels(keys, out, placed);
  // Every pixel's n + 1 draws in one vectorised loop, where a call per pixel spent more on
  // starting the loop than on drawing. A pixel whose spatial pattern placed fewer points uses
  // a prefix of them, as generate() draws it.
  thread_local std::vector<std::uint64_t> draws;
  draws.resize(keys.size() * (n + 1));
  SplitMix64::fill_each(keys, n + 1, draws.data(), time_stream);
  for (std::size_t p = 0; p < keys.size(); ++p) {
    SplitMix64 rng(keys[p], time_stream);
    rng.discard(placed[p] + 1);
    pad_times(draws.data() + p * (n + 1), rng, out.subspan(p * n, placed[p]));
  }
}

}  // namespace shutter
