#include "render/exact_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <numeric>
#include <vector>

#include "core/error.h"
#include "core/stop_request.h"
#include "render/exact_frame.h"
#include "render/part.h"
#include "render/pixel_passes.h"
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
                             const PixelFilter& filter, double tolerance, PassSet passes,
                             std::shared_ptr<const std::vector<std::string>> matte_names)
    : scene_(scene),
      width_(width),
      height_(height),
      shutter_(shutter),
      radius_(filter.radius()),
      tolerance_(tolerance),
      passes_(passes),
      matte_names_(std::move(matte_names)) {
  if (const std::string why = unsupported(scene, filter); !why.empty()) {
    throw InputError(scene.source + ": --integrator exact cannot render this: " + why);
  }
  if (!passes_.cryptomatte) return;
  // "wheel0" names the object's only part, "wheel0/spokes" one of several.
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const std::string object = matte_name(scene.label(i));
    auto& ids = part_ids_.emplace_back();
    for (std::uint32_t id = 1; id < matte_names_->size(); ++id) {
      const std::string& name = (*matte_names_)[id];
      if (name == object) ids.emplace_back("", id);
      if (name.starts_with(object + "/")) ids.emplace_back(name.substr(object.size() + 1), id);
    }
  }
}

std::uint32_t ExactRenderer::part_id(std::size_t object, std::string_view part) const {
  for (const auto& [name, id] : part_ids_[object]) {
    if (name == part) return id;
  }
  return 0;  // a part the geometry leaves out (a hub of radius 0) covers nothing
}

struct ExactRenderer::Exposure {
  Exposure(const ExactRenderer& r, std::int64_t number)
      : film(r.scene_.camera, r.width_, r.height_),
        interval(r.shutter_.interval_of(number, r.scene_.frame_duration())),
        frame{.film = film,
              .shutter = r.shutter_,
              .open = interval.open,
              .close = interval.close,
              .readout = film.readout_skew() * r.scene_.frame_duration(),
              .duration = r.scene_.duration(),
              .radius = r.radius_,
              // Under a rolling shutter every strip of a pixel is integrated to it, and a
              // pixel takes tens of strips where edges move.
              .tolerance = r.tolerance_ / (film.rolling() ? 16 : 1),
              .camera_speed = film.image_speed(),
              .background = r.scene_.background} {
    for (const auto& object : r.scene_.objects) coverages.push_back(object->exact(frame));
  }
  Camera film;
  Shutter::Interval interval;  // the first readout line's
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

RenderedFrame ExactRenderer::render_frame(std::int64_t frame, FrameStats* stats) const {
  FrameMeter meter;
  const auto exposure = expose(frame);
  const auto& coverages = exposure->coverages;
  const Camera& film = exposure->film;
  // Under a rolling shutter, each line of pixels along the readout gets its strips across it.
  std::vector<int> strips;
  double evaluations = 1;
  if (film.rolling()) {
    const int lines = film.readout_by_rows() ? height_ : width_;
    for (int line = 0; line < lines; ++line) strips.push_back(readout_strips(*exposure, line));
    evaluations = 3 * std::accumulate(strips.begin(), strips.end(), 0.0) / lines;
  }
  refuse_work(frame, frame_work(coverages, width_, height_, radius_) * evaluations);
  meter.scene_built();

  RenderedFrame out{.beauty = Image(width_, height_),
                    .passes = frame_passes(passes_, width_, height_, matte_names_)};
  for_each_tile(TileGrid(width_, height_), meter, [&](const TileRect& tile, TileCounters&) {
    for (int py = tile.y0; py < tile.y1; ++py) {
      for (int px = tile.x0; px < tile.x1; ++px) {
        // One exact pixel can take long where many parts cross it many times.
        abandon_frame_if_stop_requested();
        if (film.rolling()) {
          out.beauty.at(px, py) =
              rolled_pixel(*exposure, px, py, strips[film.readout_by_rows() ? py : px]);
          continue;
        }
        const std::size_t index = static_cast<std::size_t>(py) * width_ + px;
        out.beauty.at(px, py) = global_pixel(
            *exposure, px, py, out.passes.mattes.empty() ? nullptr : &out.passes.mattes[index]);
      }
    }
  });
  meter.finish(stats);
  return out;
}

Color ExactRenderer::global_pixel(const Exposure& exposure, int px, int py,
                                  MatteRanks* mattes) const {
  const FilmPixel pixel = film_pixel(px, py, radius_);
  thread_local std::vector<PartFraction> parts;
  thread_local PixelPassSums shares;
  shares.clear();
  ExactValue value{.color = scene_.background, .parts = mattes ? &parts : nullptr};
  for (std::size_t i = 0; i < exposure.coverages.size(); ++i) {
    parts.clear();
    exposure.coverages[i]->add(pixel, value);
    if (!mattes) continue;
    for (const PartFraction& p : parts) {
      const std::uint32_t id = part_id(i, p.part);
      if (p.fraction != 0 && id != 0) shares.add(id, p.fraction);
    }
  }
  // The fractions are of the pixel's area already: the weights sum to 1.
  if (mattes) shares.rank_mattes(1.0, 1.0, false, *mattes);
  return value.color;
}

void ExactRenderer::refuse_work(std::int64_t frame, double work) const {
  if (work <= max_frame_work) return;
  char estimate[32];
  std::snprintf(estimate, sizeof estimate, "%.2g", work);
  throw InputError(scene_.source + ": frame " + std::to_string(frame) +
                   ": the exact integrator would compute some " + estimate +
                   " areas for it, well over ten minutes of work; lower the resolution, the "
                   "speed or the shutter angle, or render a reference with many samples "
                   "instead, e.g. --pattern sobol --spp 65536");
}

namespace {

// A colour in double precision: the sum of a pixel's strips.
struct Rgb {
  double r = 0, g = 0, b = 0;
};
Rgb operator+(Rgb a, Rgb b) {
  return {a.r + b.r, a.g + b.g, a.b + b.b};
}
Rgb operator-(Rgb a, Rgb b) {
  return {a.r - b.r, a.g - b.g, a.b - b.b};
}
double magnitude(Rgb a) {
  return std::max({std::abs(a.r), std::abs(a.g), std::abs(a.b)});
}

// The readout's lines, and where along the readout a pixel's box lies.
struct ReadoutAxis {
  bool rows;  // the delay changes down the film: each line is a row
  double along(double x, double y) const { return rows ? y : x; }
  double delay(const Camera& film, double at) const {
    return rows ? film.readout_delay(0, at) : film.readout_delay(at, 0);
  }
};

}  // namespace

// Strips enough to start from that no part moves more than a quarter of a pixel while the
// readout crosses one: motion is asked over the delay across the box, at the opening, middle
// and closing of the first line's exposure delayed to this line's, so that a part passing
// mid-exposure counts.
int ExactRenderer::readout_strips(const Exposure& exposure, int line) const {
  const Camera& film = exposure.film;
  const ReadoutAxis axis{film.readout_by_rows()};
  const double frame_duration = scene_.frame_duration();
  const double a = axis.delay(film, line + 0.5 - radius_) * frame_duration;
  const double b = axis.delay(film, line + 0.5 + radius_) * frame_duration;
  const double from = std::min(a, b), spread = std::abs(b - a);
  const Shutter::Interval first = exposure.interval;
  const int length = axis.rows ? width_ : height_;
  double fastest = 0;
  for (int at = 0; at < length; ++at) {
    const Point2 centre = axis.rows ? Point2{at + 0.5, line + 0.5} : Point2{line + 0.5, at + 0.5};
    for (const auto& object : scene_.objects) {
      for (const double t : {first.open, 0.5 * (first.open + first.close), first.close}) {
        const auto motion = object->film_motion(film, centre, radius_ * std::numbers::sqrt2,
                                                t + from, t + from + spread, scene_.duration());
        if (motion) fastest = std::max(fastest, motion->fastest);
      }
    }
  }
  return static_cast<int>(std::clamp(std::ceil(4 * fastest), 1.0, 4096.0));
}

namespace {

// A strip's value (what it adds to the background) taken at its middle line's delay is off
// by about the delay across it times how fast an edge inside moves: first order in its width,
// so the error of two halves is about their difference from the whole. Halving until that
// difference is within the tolerance follows each moving edge down alone, and leaves the
// strips without one whole.
template <class StripValue>
Rgb refine_strip(const StripValue& value, double lo, double hi, Rgb whole, double tolerance,
                 int depth) {
  const double mid = 0.5 * (lo + hi);
  const Rgb left = value(lo, mid), right = value(mid, hi);
  if (depth == 0 || magnitude(left + right - whole) <= tolerance) return left + right;
  return refine_strip(value, lo, mid, left, tolerance, depth - 1) +
         refine_strip(value, mid, hi, right, tolerance, depth - 1);
}

}  // namespace

// The pixel's box cut across the readout into strips, each a box whose area every coverage
// integrates exactly over the exposure opening at the strip's middle delay, and each refined
// by halving (refine_strip) until its delay's spread no longer matters.
Color ExactRenderer::rolled_pixel(const Exposure& exposure, int px, int py, int strips) const {
  const ReadoutAxis axis{exposure.film.readout_by_rows()};
  const FilmPixel whole = film_pixel(px, py, radius_);
  auto value = [&](double lo, double hi) {
    FilmPixel strip = whole;
    (axis.rows ? strip.box.y0 : strip.box.x0) = lo;
    (axis.rows ? strip.box.y1 : strip.box.x1) = hi;
    strip.delay = axis.delay(exposure.film, 0.5 * (lo + hi)) * scene_.frame_duration();
    ExactValue added;
    for (const auto& coverage : exposure.coverages) coverage->add(strip, added);
    return Rgb{added.color.r, added.color.g, added.color.b};
  };
  const double from = axis.along(whole.box.x0, whole.box.y0), step = 2 * radius_ / strips;
  Rgb sum{};
  for (int k = 0; k < strips; ++k) {
    const double lo = from + k * step, hi = k + 1 == strips ? from + 2 * radius_ : lo + step;
    sum = sum + refine_strip(value, lo, hi, value(lo, hi), tolerance_, 40);
  }
  return scene_.background +
         Color{static_cast<float>(sum.r), static_cast<float>(sum.g), static_cast<float>(sum.b)};
}

}  // namespace shutter
