#include "render/pixel_passes.h"

#include <algorithm>

namespace shutter {

MatteRanks PixelPassSums::mattes(double weight, double positive_weight,
                                 bool positive_only) const {
  // Each share once, then the largest first. Equal shares go by object id, so that the order
  // never depends on which sample came first.
  thread_local std::vector<PartShare> shares;  // kept: no allocation per pixel
  shares.clear();
  for (const PartSums& p : parts_) {
    shares.push_back(
        {p.object, static_cast<float>(share_of(p, weight, positive_weight, positive_only))});
  }
  const auto before = [](const PartShare& a, const PartShare& b) {
    return a.coverage != b.coverage ? a.coverage > b.coverage : a.object < b.object;
  };
  const auto ranked = shares.begin() + std::min<std::ptrdiff_t>(shares.size(), matte_ranks);
  std::partial_sort(shares.begin(), ranked, shares.end(), before);
  MatteRanks ranks{};
  std::copy(shares.begin(), ranked, ranks.begin());
  return ranks;
}

FramePasses frame_passes(const PassSet& passes, int width, int height,
                         std::shared_ptr<const std::vector<std::string>> matte_names) {
  const auto pixels = static_cast<std::size_t>(width) * height;
  FramePasses out;
  if (passes.vectors) out.vectors.resize(pixels);
  if (passes.cryptomatte) {
    out.mattes.resize(pixels);
    out.matte_names = std::move(matte_names);
  }
  if (passes.samples) out.samples.resize(pixels);
  if (passes.depth) out.depth.resize(pixels);
  return out;
}

}  // namespace shutter
