#include "core/split_mix64.h"

#include "core/vector_clones.h"

namespace shutter {

namespace {

// Output i of a sequence starting at `base`. Each output is independent of the others, so the
// loop below vectorises; with AVX2 and, better, AVX-512's 64-bit multiply it does 4 or 8 at a
// time. Integer arithmetic: every version gives the same bits.
SHUTTER_VECTOR_CLONES
void fill_from(std::uint64_t base, std::uint64_t* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = mix64(base + (i + 1) * SplitMix64::gamma);
}

}  // namespace

void SplitMix64::fill(std::span<std::uint64_t> out) {
  fill_from(state_, out.data(), out.size());
  state_ += out.size() * gamma;
}

}  // namespace shutter
