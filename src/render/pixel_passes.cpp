#include "render/pixel_passes.h"

#include <algorithm>

namespace shutter {

void PixelPassSums::rank_mattes(double weight, double positive_weight, bool positive_only,
                                MatteRanks& ranks) const {
  // Each share inserted once into the ranks, the largest first; a pixel sees few parts, so
  // insertion beats sorting them all. Equal shares go by object id, so that the order never
  // depends on which sample came first.
  const auto before = [](const PartShare& a, const PartShare& b) {
    return a.coverage != b.coverage ? a.coverage > b.coverage : a.object < b.object;
  };
  ranks = {};
  int filled = 0;
  for (const PartSums& p : parts_) {
    const PartShare share{
        p.object, static_cast<float>(share_of(p, weight, positive_weight, positive_only))};
    if (filled == matte_ranks && !before(share, ranks[matte_ranks - 1])) continue;
    int at = std::min(filled, matte_ranks - 1);
    for (; at > 0 && before(share, ranks[at - 1]); --at) ranks[at] = ranks[at - 1];
    ranks[at] = share;
    filled = std::min(filled + 1, matte_ranks);
  }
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
