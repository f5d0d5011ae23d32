#include "render/pixel_pass_writer.h"

#include "render/motion_vectors.h"

namespace shutter {

void PixelPassWriter::write(const PixelPassSums& sums, double weight, double positive_weight,
                            bool positive_only, std::size_t samples, std::size_t index,
                            FramePasses& out) const {
  if (!out.vectors.empty()) {
    out.vectors[index] = sums.vector(
        weight, positive_weight, positive_only,
        [&](std::uint32_t object, const Vec3& point, double time) {
          return sample_motion(camera_, parts_[object - 1], point, time, frame_interval_);
        });
  }
  if (!out.mattes.empty()) sums.rank_mattes(weight, positive_weight, positive_only, out.mattes[index]);
  if (!out.samples.empty()) out.samples[index] = static_cast<float>(samples);
  if (!out.depth.empty()) out.depth[index] = sums.nearest();
}

}  // namespace shutter
