#include "render/pixel_passes.h"

namespace shutter {

MatteRanks PixelPassSums::mattes(double weight, double positive_weight,
                                 bool positive_only) const {
  // The largest shares by selection, a rank at a time: a pixel holds a few parts, and sorting
  // them would allocate. Equal shares go by object id, so that the order never depends on
  // which sample came first.
  MatteRanks ranks{};
  auto before = [](const PartShare& a, const PartShare& b) {
    return a.coverage != b.coverage ? a.coverage > b.coverage : a.object < b.object;
  };
  for (int rank = 0; rank < matte_ranks; ++rank) {
    PartShare best{};
    for (const PartSums& p : parts_) {
      const PartShare candidate{
          p.object, static_cast<float>(share_of(p, weight, positive_weight, positive_only))};
      const bool taken = rank > 0 && !before(ranks[rank - 1], candidate);
      if (!taken && (best.object == 0 || before(candidate, best))) best = candidate;
    }
    if (best.object == 0) break;
    ranks[rank] = best;
  }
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
