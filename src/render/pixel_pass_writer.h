#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/pass_set.h"
#include "core/rendered_frame.h"
#include "render/part.h"
#include "render/pixel_passes.h"
#include "render/sample_value.h"
#include "scene/camera.h"

namespace shutter {

// How a sampling integrator's samples go into the passes a render asks for, and a finished
// pixel's sums into the frame's passes: one rule for the pattern integrator and the
// progressive refiner, so that both write the same passes from the same samples.
class PixelPassWriter {
 public:
  PixelPassWriter(const PassSet& passes, const Camera& camera, const std::vector<Part>& parts,
                  double frame_interval)
      : passes_(passes), camera_(camera), parts_(parts), frame_interval_(frame_interval) {}

  // Whether samples add to per-pixel sums at all (the sample count needs none of them).
  bool per_sample() const { return passes_.vectors || passes_.cryptomatte || passes_.depth; }
  // Whether they need where and when each sample hit.
  bool needs_hits() const { return passes_.vectors || passes_.depth; }

  // A sample of filter weight w that saw `object` (not the sky, which adds only weight, and
  // the beauty's sums hold that). hit_of() gives its SampleHit, asked only when needs_hits().
  template <class HitOf>
  void add(PixelPassSums& sums, std::uint32_t object, double w, HitOf&& hit_of) const {
    if (!needs_hits()) {
      sums.add(object, w);
      return;
    }
    const SampleHit hit = hit_of();
    if (passes_.depth) sums.add_depth(static_cast<float>(camera_.view_depth(hit.point, hit.time)));
    if (passes_.vectors) {
      sums.add(object, w, hit.point, hit.time);
    } else {
      sums.add(object, w);
    }
  }

  // A finished pixel's passes into the frame's at `index`, for a beauty whose weights summed
  // to `weight` over all samples and `positive_weight` over those of positive weight, as
  // `positive_only` says, from `samples` samples.
  void write(const PixelPassSums& sums, double weight, double positive_weight, bool positive_only,
             std::size_t samples, std::size_t index, FramePasses& out) const;

 private:
  const PassSet& passes_;
  const Camera& camera_;
  const std::vector<Part>& parts_;
  double frame_interval_;
};

}  // namespace shutter
