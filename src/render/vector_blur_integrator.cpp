#include "render/vector_blur_integrator.h"

#include "render/frame_meter.h"
#include "render/sharp_instant.h"
#include "render/straight_line_blur.h"

namespace shutter {

VectorBlurIntegrator::VectorBlurIntegrator(const SceneGeometry& geometry, const Pattern& pattern,
                                           const PixelFilter& filter,
                                           const RenderSettings& settings)
    : sharp_(geometry, pattern, filter, sharp_instant(settings)),
      half_exposure_(0.5 * (settings.shutter.close() - settings.shutter.open())),
      asked_(settings.passes) {}

RenderedFrame VectorBlurIntegrator::render_frame(std::int64_t frame, FrameStats* stats) const {
  const auto start = FrameMeter::Clock::now();
  RenderedFrame sharp = sharp_.render_frame(frame, stats);
  const int width = sharp.beauty.width(), height = sharp.beauty.height();
  RenderedFrame out{.beauty = straight_line_blur(
                        sharp.beauty, PassMotion(sharp.passes, width, height), half_exposure_),
                    .passes = std::move(sharp.passes)};
  keep_asked_passes(asked_, out.passes);
  if (stats) {
    stats->seconds = std::chrono::duration<double>(FrameMeter::Clock::now() - start).count();
  }
  return out;
}

std::string VectorBlurIntegrator::unsupported(const Scene& scene, const Shutter& shutter) {
  if (!shutter.uniform()) {
    return "it spreads each pixel's blur evenly over the open interval: it needs --shutter-shape "
           "box";
  }
  if (scene.camera.readout.rolls()) {
    return "its vectors are one instant's, for the whole film, and a rolling readout exposes "
           "each line at its own time";
  }
  return "";
}

}  // namespace shutter
