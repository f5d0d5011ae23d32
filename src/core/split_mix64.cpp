#include "core/split_mix64.h"

#include "core/vector_clones.h"

namespace shutter {

namespace {

// Outputs 1..n of the sequences whose states start at bases[p] + offset, p < count, one after
// another. Each output is independent of the others, so the inner loop vectorises; with AVX2
// and, better, AVX-512's 64-bit multiply it does 4 or 8 at a time. Integer arithmetic: every
// version gives the same bits.
SHUTTER_VECTOR_CLONES
void fill_from(const std::uint64_t* bases, std::uint64_t offset, std::size_t count,
               std::size_t n, std::uint64_t* out) {
  for (std::size_t p = 0; p < count; ++p) {
    const std::uint64_t base = bases[p] + offset;
    for (std::size_t i = 0; i < n; ++i) {
      out[p * n + i] = mix64(base + (i + 1) * SplitMix64::gamma);
    }
  }
}

}  // namespace

void SplitMix64::fill_each(std::span<const std::uint64_t> keys, std::size_t n, std::uint64_t* out,
                           std::uint64_t stream) {
  // A key's state, as the constructor sets it for the stream.
  fill_from(keys.data(), SplitMix64(0, stream).state_, keys.size(), n, out);
}

void SplitMix64::fill(std::span<std::uint64_t> out) {
  fill_from(&state_, 0, 1, out.size(), out.data());
  discard(out.size());
}

}  // namespace shutter
