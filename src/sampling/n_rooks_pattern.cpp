#include "sampling/n_rooks_pattern.h"

#include "core/vector_clones.h"
#include "sampling/slab_coordinates.h"

namespace shutter {

namespace {

// Point i in slab i of x, at its place there.
SHUTTER_VECTOR_CLONES
void write_x_slabs(const std::uint64_t* places, std::size_t n, SamplePoint* out) {
  const double scale = slab_scale(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i].x = slab_coordinate(slab_place(i, field(places[i], 0)), scale);
  }
}

}  // namespace

std::size_t NRooksPattern::generate(std::uint64_t key, std::span<SamplePoint> out) const {
  const std::size_t n = out.size();
  SplitMix64 rng(key);
  // One draw per point (its places within the x, y and t slabs), then one per shuffled axis.
  thread_local std::vector<std::uint64_t> draws;  // no allocation per pixel
  draws.resize(n + (dims_ == 3 ? 2 : 1));
  rng.fill(draws);
  const std::span<const std::uint64_t> places(draws.data(), n);
  const std::size_t stride = sizeof(SamplePoint) / sizeof(double);
  // Slab i of x holds point i: relabelling the points by their x slab leaves the set the same,
  // so only y and t need an order.
  write_x_slabs(places.data(), n, out.data());
  shuffles_.strata(draws[n], places, 1, rng, &out.data()->y, stride);
  if (dims_ == 3) {
    shuffles_.strata(draws[n + 1], places, 2, rng, &out.data()->t, stride);
  } else {
    for (SamplePoint& p : out) p.t = 0;
  }
  return out.size();
}

}  // namespace shutter
