#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/pass_set.h"
#include "core/rendered_frame.h"
#include "core/vec3.h"

namespace shutter {

// One pixel's passes while its samples come in, weighted by the same filter weights as its
// beauty, and what they come to once all are in (docs/passes.md). Each part's weight is kept
// twice, over all samples and over those of positive weight, so that a pixel whose beauty
// takes its filter's positive lobe (filter/positive_lobe.h) takes it in its passes too.
//
// Vectors are not followed sample by sample: each part's samples are summed into their
// weighted mean hit point and time, and the part's motion is followed from there once per
// pixel. Exact for the translations and steady turns the scenes' parts make (their chords are
// affine in the point), and second order in a pixel's extent for a pinhole's perspective or a
// turn that speeds up; a pixel's vector is then Σ share · the part's, the sky's being zero.
class PixelPassSums {
 public:
  // Keeps its storage: a thread reuses one per lane without allocating.
  void clear() {
    parts_.clear();
    nearest_ = sky_depth;
  }

  // A sample of filter weight w that saw object `object` (not 0, the sky, which adds nothing
  // but weight) at world point `hit` at `time` (seconds).
  void add(std::uint32_t object, double w, const Vec3& hit, double time) {
    PartSums& p = part(object);
    // Without a branch: w's sign is as unpredictable as the filter's lobes.
    const double positive = std::max(w, 0.0);
    p.weight.all += w;
    p.weight.positive += positive;
    p.centroid = p.centroid + hit * positive;
    p.time += positive * time;
  }
  // The same without the hit point, when no vector is asked for.
  void add(std::uint32_t object, double w) { part(object).weight.add(w); }
  // A sample that saw a surface at `depth` along the view.
  void add_depth(float depth) { nearest_ = std::min(nearest_, depth); }
  float nearest() const { return nearest_; }

  // The pixel's vector and matte ranks, for a beauty whose weights summed to `weight` over
  // all samples and `positive_weight` over those of positive weight, as `positive_only` says.
  // motion_of(object, point, time) is the MotionVector of the object's surface at `point`.
  template <class MotionOf>
  MotionVector vector(double weight, double positive_weight, bool positive_only,
                      MotionOf&& motion_of) const {
    double v[4] = {};
    for (const PartSums& p : parts_) {
      if (p.weight.positive <= 0) continue;
      const double share = share_of(p, weight, positive_weight, positive_only);
      const MotionVector m = motion_of(p.object, p.centroid * (1 / p.weight.positive),
                                       p.time / p.weight.positive);
      v[0] += share * m.forward_u;
      v[1] += share * m.forward_v;
      v[2] += share * m.backward_u;
      v[3] += share * m.backward_v;
    }
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
            static_cast<float>(v[3])};
  }
  // Written in place: ranks built on the stack and copied out are read back in wider loads
  // than they were stored with, which stalls store-to-load forwarding.
  void rank_mattes(double weight, double positive_weight, bool positive_only,
                   MatteRanks& ranks) const;

 private:
  // A part's weight over all its samples and over those of positive weight.
  struct Weight {
    double all = 0, positive = 0;
    void add(double w) {
      all += w;
      if (w > 0) positive += w;
    }
  };
  struct PartSums {
    std::uint32_t object;
    Weight weight;
    Vec3 centroid{0, 0, 0};  // Σ w · hit over the samples of positive weight
    double time = 0;         // Σ w · time over them
  };
  PartSums& part(std::uint32_t object) {
    for (PartSums& p : parts_) {
      if (p.object == object) return p;
    }
    return parts_.emplace_back(PartSums{.object = object, .weight = {}});
  }
  static double share_of(const PartSums& p, double weight, double positive_weight,
                         bool positive_only) {
    const double total = positive_only ? positive_weight : weight;
    return total != 0 ? (positive_only ? p.weight.positive : p.weight.all) / total : 0.0;
  }

  std::vector<PartSums> parts_;
  float nearest_ = sky_depth;
};

// The passes of a w x h frame that `passes` asks for, sized and zeroed; the matte names from
// the render's parts.
FramePasses frame_passes(const PassSet& passes, int width, int height,
                         std::shared_ptr<const std::vector<std::string>> matte_names);

}  // namespace shutter
