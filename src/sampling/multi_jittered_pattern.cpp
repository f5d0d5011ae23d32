#include "sampling/multi_jittered_pattern.h"

#include "sampling/permutation.h"
#include "sampling/strata.h"

namespace shutter {

std::size_t MultiJitteredPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const Strata s = balanced_strata(out.size(), 2);
  const std::size_t m = s.nx, n = s.ny;  // m columns, n rows
  Pcg32 rng(key);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < m; ++i) {
      SamplePoint& p = out[j * m + i];
      p.x = (static_cast<double>(i) + (static_cast<double>(j) + rng.next_double()) / n) / m;
      p.y = (static_cast<double>(j) + (static_cast<double>(i) + rng.next_double()) / m) / n;
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = j + rng.next_below(static_cast<std::uint32_t>(n - j));
      std::swap(out[j * m + i].x, out[k * m + i].x);
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t k = i + rng.next_below(static_cast<std::uint32_t>(m - i));
      std::swap(out[j * m + i].y, out[j * m + k].y);
    }
  }
  if (dims_ == 3) {
    thread_local std::vector<std::uint32_t> scratch;  // no allocation per pixel
    shuffled_strata(rng, scratch, out.size(), &out.data()->t, sizeof(SamplePoint) / sizeof(double));
  } else {
    for (SamplePoint& p : out) p.t = 0;
  }
  return out.size();
}

}  // namespace shutter
