#include "render/pixel_passes.h"

#include <algorithm>

namespace shutter {

namespace {

float ratio(double sum, double weight) {
  return weight != 0 ? static_cast<float>(sum / weight) : 0.0f;
}

}  // namespace

MotionVector PixelPassSums::vector(double weight, double positive_weight,
                                   bool positive_only) const {
  float v[4];
  for (int i = 0; i < 4; ++i) {
    v[i] = positive_only ? ratio(vector_[i].positive, positive_weight)
                         : ratio(vector_[i].all, weight);
  }
  return {v[0], v[1], v[2], v[3]};
}

MatteRanks PixelPassSums::mattes(double weight, double positive_weight,
                                 bool positive_only) const {
  std::vector<PartShare> shares;
  shares.reserve(weights_.size());
  for (const ObjectWeight& o : weights_) {
    shares.push_back({o.object, positive_only ? ratio(o.weight.positive, positive_weight)
                                              : ratio(o.weight.all, weight)});
  }
  // Largest first; equal shares by object id, so that the order never depends on which
  // sample came first.
  std::ranges::sort(shares, [](const PartShare& a, const PartShare& b) {
    return a.coverage != b.coverage ? a.coverage > b.coverage : a.object < b.object;
  });
  MatteRanks ranks{};
  std::copy_n(shares.begin(), std::min<std::size_t>(shares.size(), matte_ranks), ranks.begin());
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
