#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/pass_set.h"
#include "core/rendered_frame.h"

namespace shutter {

// One pixel's passes while its samples come in, weighted by the same filter weights as its
// beauty, and what they come to once all are in (docs/passes.md). Each sum is kept twice, over
// all samples and over those of positive weight, so that a pixel whose beauty takes its
// filter's positive lobe (filter/positive_lobe.h) takes it in its passes too.
class PixelPassSums {
 public:
  // Keeps its storage: a thread reuses one per lane without allocating.
  void clear() {
    for (auto& s : vector_) s = {};
    weights_.clear();
    nearest_ = sky_depth;
  }

  // A sample that saw a surface at `depth` along the view.
  void add_depth(float depth) { nearest_ = std::min(nearest_, depth); }
  float nearest() const { return nearest_; }

  // A sample of filter weight w that saw object `object` (0: the background) moving by
  // `motion` (null unless vectors are asked for).
  void add(std::uint32_t object, double w, const MotionVector* motion) {
    if (motion) {
      const float parts[4] = {motion->forward_u, motion->forward_v, motion->backward_u,
                              motion->backward_v};
      for (int i = 0; i < 4; ++i) vector_[i].add(w * parts[i], w);
    }
    if (object == 0) return;
    for (ObjectWeight& o : weights_) {
      if (o.object == object) {
        o.weight.add(w, w);
        return;
      }
    }
    weights_.push_back({object, {}});
    weights_.back().weight.add(w, w);
  }

  // The pixel's vector and matte ranks, for a beauty whose weights summed to `weight` over
  // all samples and `positive_weight` over those of positive weight, as `positive_only` says.
  MotionVector vector(double weight, double positive_weight, bool positive_only) const;
  MatteRanks mattes(double weight, double positive_weight, bool positive_only) const;

 private:
  struct Sum {
    double all = 0, positive = 0;
    void add(double value, double w) {
      all += value;
      if (w > 0) positive += value;
    }
  };
  struct ObjectWeight {
    std::uint32_t object;
    Sum weight;
  };
  Sum vector_[4];
  std::vector<ObjectWeight> weights_;
  float nearest_ = sky_depth;
};

// The passes of a w x h frame that `passes` asks for, sized and zeroed; the matte names from
// the render's parts.
FramePasses frame_passes(const PassSet& passes, int width, int height,
                         std::shared_ptr<const std::vector<std::string>> matte_names);

}  // namespace shutter
