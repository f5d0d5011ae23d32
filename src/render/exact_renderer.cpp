#include "render/exact_renderer.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/error.h"
#include "core/stop_request.h"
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

FilmPixel film_pixel(int px, int py, double radius) {
  const Box2 box{px + 0.5 - radius, py + 0.5 - radius, px + 0.5 + radius, py + 0.5 + radius};
  return {.x = px, .y = py, .box = box, .area = box.area()};
}

// The fewest areas the frame's pixels will compute (ExactCoverage::work), estimated from a
// lattice of at most about 2^16 of them, so that the estimate costs little beside the frame.
double frame_work(const std::vector<std::unique_ptr<ExactCoverage>>& coverages, int width,
                  int height, double radius) {
  const int stride = std::max(1, static_cast<int>(std::sqrt(double(width) * height / 65536.0)));
  double work = 0;
  for (int py = stride / 2; py < height; py += stride) {
    for (int px = stride / 2; px < width; px += stride) {
      for (const auto& coverage : coverages) work += coverage->work(film_pixel(px, py, radius));
    }
  }
  return work * stride * stride;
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

struct ExactRenderer::Exposure {
  Exposure(const ExactRenderer& r, std::int64_t number)
      : film(r.scene_.camera, r.width_, r.height_),
        interval(r.shutter_.interval_of(number, r.scene_.frame_duration())),
        frame{.film = film,
              .shutter = r.shutter_,
              .open = interval.open,
              .close = interval.close,
              .duration = r.scene_.duration(),
              .radius = r.radius_,
              .tolerance = r.tolerance_,
              .camera_speed = film.image_speed(),
              .background = r.scene_.background} {
    for (const auto& object : r.scene_.objects) coverages.push_back(object->exact(frame));
  }
  Camera film;
  Shutter::Interval interval;
  ExactFrame frame;
  std::vector<std::unique_ptr<ExactCoverage>> coverages;
};

std::unique_ptr<const ExactRenderer::Exposure> ExactRenderer::expose(std::int64_t frame) const {
  auto exposure = std::make_unique<const Exposure>(*this, frame);
  std::vector<FilmFootprint> footprints;
  for (const auto& coverage : exposure->coverages) footprints.push_back(coverage->footprint());
  // Only what falls inside some pixel's filter square counts.
  const Box2 film{-radius_, -radius_, width_ + radius_, height_ + radius_};
  if (const auto pair = first_overlap(footprints, film)) {
    throw InputError(scene_.source + ": frame " + std::to_string(frame) + ": " +
                     scene_.label(pair->first) + " and " + scene_.label(pair->second) +
                     " may cover the same part of the film; the exact integrator adds objects' "
                     "coverages and does not resolve which is in front. Move them apart, or "
                     "render a reference with many samples instead, e.g. --pattern sobol "
                     "--spp 65536");
  }
  return exposure;
}

void ExactRenderer::check_frames(std::span<const std::int64_t> frames) const {
  for (const std::int64_t frame : frames) expose(frame);
}

Image ExactRenderer::render(std::int64_t frame, FrameStats* stats) const {
  FrameMeter meter;
  const auto exposure = expose(frame);
  const auto& coverages = exposure->coverages;
  if (const double work = frame_work(coverages, width_, height_, radius_); work > max_frame_work) {
    char estimate[32];
    std::snprintf(estimate, sizeof estimate, "%.2g", work);
    throw InputError(
        scene_.source + ": frame " + std::to_string(frame) +
        ": the exact integrator would compute some " + estimate +
        " areas for it, well over ten minutes of work; lower the resolution, the speed or the "
        "shutter angle, or render a reference with many samples instead, e.g. "
        "--pattern sobol --spp 65536");
  }
  meter.scene_built();

  Image image(width_, height_);
  for_each_tile(TileGrid(width_, height_), meter, [&](const TileRect& tile, TileCounters&) {
    for (int py = tile.y0; py < tile.y1; ++py) {
      for (int px = tile.x0; px < tile.x1; ++px) {
        // One exact pixel can take long where many parts cross it many times.
        abandon_frame_if_stop_requested();
        const FilmPixel pixel = film_pixel(px, py, radius_);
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
