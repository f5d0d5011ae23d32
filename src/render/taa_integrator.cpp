#include "render/taa_integrator.h"

#include <chrono>

#include "filter/pixel_filter.h"
#include "render/frame_meter.h"
#include "render/pass_motion.h"
#include "render/sharp_instant.h"
#include "render/taa_resolve.h"
#include "sampling/radical_inverse.h"

namespace shutter {

namespace {

// Frames in a cycle of jitter offsets: Unreal's and most engines' choice.
constexpr std::uint64_t jitter_cycle = 8;

// The same n sub-pixel offsets for every pixel of one frame: the k-th point of frame f is
// point f·n + k of the Halton (2, 3) sequence, modulo the cycle, from index 1 (index 0 is the
// pixel's corner).
class FrameJitter final : public BasicPattern {
 public:
  FrameJitter(std::int64_t frame, std::size_t n)
      : BasicPattern("taa-jitter", 2, {}), first_(static_cast<std::uint64_t>(frame) * n), n_(n) {}

  std::size_t generate(std::uint64_t /*key*/, std::span<SamplePoint> out) const override {
    for (std::size_t k = 0; k < out.size(); ++k) {
      const std::uint64_t index = (first_ + k) % (jitter_cycle * n_) + 1;
      out[k] = {radical_inverse(2, index), radical_inverse(3, index), 0};
    }
    return out.size();
  }

 private:
  std::uint64_t first_;
  std::size_t n_;
};

void add_counts(const FrameStats& part, FrameStats& total) {
  total.samples += part.samples;
  total.short_pixels += part.short_pixels;
  total.build_seconds += part.build_seconds;
  total.tile_seconds += part.tile_seconds;
  total.pattern_seconds += part.pattern_seconds;
}

}  // namespace

TaaIntegrator::TaaIntegrator(const SceneGeometry& geometry, const RenderSettings& settings,
                             double blend)
    : geometry_(geometry),
      current_(sharp_instant(settings)),
      blend_(blend),
      box_(make_filter("box", 0.5)),
      asked_(settings.passes) {}

RenderedFrame TaaIntegrator::step(std::int64_t frame, const Image& history,
                                  FrameStats& stats) const {
  const FrameJitter jitter(frame, static_cast<std::size_t>(current_.samples_per_pixel));
  const FrameRenderer renderer(geometry_, jitter, *box_, current_);
  FrameStats rendered;
  RenderedFrame current = renderer.render_frame(frame, &rendered);
  add_counts(rendered, stats);
  const PassMotion motion(current.passes, current_.width, current_.height);
  RenderedFrame out{.beauty = taa_resolve(current.beauty, history, motion, blend_),
                    .passes = std::move(current.passes)};
  keep_asked_passes(asked_, out.passes);
  return out;
}

RenderedFrame TaaIntegrator::render_frame(std::int64_t frame, FrameStats* stats) const {
  const auto start = FrameMeter::Clock::now();
  const std::lock_guard lock(kept_lock_);
  FrameStats total;
  std::int64_t next = 0;
  RenderedFrame output;
  if (kept_ && kept_->frame <= frame) {
    next = kept_->frame + 1;
    output = std::move(kept_->output);
  }
  // Dropped before stepping, so that a frame abandoned at a stop leaves nothing half-made.
  kept_.reset();
  for (; next <= frame; ++next) output = step(next, output.beauty, total);
  kept_ = Kept{frame, output};
  if (stats) {
    *stats = total;
    stats->seconds = std::chrono::duration<double>(FrameMeter::Clock::now() - start).count();
  }
  return output;
}

std::string TaaIntegrator::unsupported(const Scene& scene) {
  if (scene.camera.readout.rolls()) {
    return "its frames are instants, and a rolling readout exposes each line at its own time";
  }
  return "";
}

}  // namespace shutter
