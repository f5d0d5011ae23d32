#include "render/exact_renderer.h"

#include <memory>
#include <vector>

#include "core/error.h"
#include "render/exact_frame.h"
#include "render/tile_loop.h"
#include "scene/camera.h"

namespace shutter {

namespace {

std::string reason(const Scene& scene, const PixelFilter& filter) {
  if (filter.name() != "box") {
    return "the exact integrator integrates over the box filter's square only, not a " +
           filter.name() + " filter";
  }
  for (const auto& object : scene.objects) {
    if (std::string why = object->exact_unsupported(scene.camera); !why.empty()) return why;
  }
  return "";
}

}  // namespace

std::string ExactRenderer::unsupported(const Scene& scene, const PixelFilter& filter) {
  const std::string why = reason(scene, filter);
  if (why.empty()) return why;
  return why +
         ". For a reference, render it with many samples instead, e.g. --pattern sobol "
         "--spp 65536";
}

ExactRenderer::ExactRenderer(const Scene& scene, int width, int height, const Shutter& shutter,
                             const PixelFilter& filter, double tolerance)
    : scene_(scene),
      width_(width),
      height_(height),
      shutter_(shutter),
      radius_(filter.radius()),
      tolerance_(tolerance) {
  if (const std::string why = unsupported(scene, filter); !why.empty()) {
    throw InputError(scene.source + ": --integrator exact cannot render this: " + why);
  }
}

Image ExactRenderer::render(std::int64_t frame, FrameStats* stats) const {
  FrameMeter meter;
  const Camera film(scene_.camera, width_, height_);
  const auto [open, close] = shutter_.interval_of(frame, scene_.frame_duration());
  const ExactFrame exposure{.film = film,
                            .shutter = shutter_,
                            .open = open,
                            .close = close,
                            .duration = scene_.duration(),
                            .radius = radius_,
                            .tolerance = tolerance_,
                            .camera_speed = length(scene_.camera.velocity),
                            .background = scene_.background};
  std::vector<std::unique_ptr<ExactCoverage>> coverages;
  for (const auto& object : scene_.objects) coverages.push_back(object->exact(exposure));
  meter.scene_built();

  Image image(width_, height_);
  for_each_tile(TileGrid(width_, height_), meter, [&](const TileRect& tile, TileCounters&) {
    for (int py = tile.y0; py < tile.y1; ++py) {
      for (int px = tile.x0; px < tile.x1; ++px) {
        const Box2 box{px + 0.5 - radius_, py + 0.5 - radius_, px + 0.5 + radius_,
                       py + 0.5 + radius_};
        const FilmPixel pixel{.x = px, .y = py, .box = box, .area = box.area()};
        Color value = scene_.background;
        for (const auto& coverage : coverages) coverage->add(pixel, value);
        image.at(px, py) = value;
      }
    }
  });
  meter.finish(stats);
  return image;
}

}  // namespace shutter
