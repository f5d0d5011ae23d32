#include "sampling/random_pattern.h"

#include <vector>

#include "sampling/draw_fields.h"

namespace shutter {

std::size_t RandomPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  SplitMix64 rng(key);
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  draws.resize(out.size());
  rng.fill(draws);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::uint64_t d = draws[i];
    out[i] = {unit_of(field(d, 0)), unit_of(field(d, 1)), dims_ == 3 ? unit_of(field(d, 2)) : 0.0};
  }
  return out.size();
}

}  // namespace shutter
