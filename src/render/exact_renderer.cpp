#include "render/exact_renderer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "core/error.h"
#include "render/adaptive_simpson.h"
#include "render/exact_area.h"
#include "scene/camera.h"

namespace shutter {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;
// Points nearer the pinhole than this (along the view axis) are clipped away.
constexpr double near_distance = 1e-6;

// A planar convex quadrilateral on the film: projected, after clipping away what lies behind
// a pinhole camera. Returns the number of film vertices written to out (0 when all is behind).
std::size_t film_polygon(const Camera& camera, const std::array<Vec3, 4>& corners, double time,
                         std::array<Point2, 8>& out) {
  if (camera.orthographic()) {
    for (std::size_t i = 0; i < 4; ++i) out[i] = camera.project(corners[i], time);
    return 4;
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3& p = corners[i];
    const Vec3& q = corners[(i + 1) % 4];
    const double dp = camera.depth(p, time) - near_distance;
    const double dq = camera.depth(q, time) - near_distance;
    if (dp >= 0) out[n++] = camera.project(p, time);
    if ((dp >= 0) != (dq >= 0)) out[n++] = camera.project(p + (q - p) * (dp / (dp - dq)), time);
  }
  return n;
}

std::array<Vec3, 4> picket_corners(const FenceDesc& f, int index, double time) {
  const Vec3 base = f.origin + f.direction * (index * f.spacing + f.velocity * time);
  const Vec3 along = f.direction * f.picket_width, up{0, f.height, 0};
  return {base, base + along, base + along + up, base + up};
}

// What an exposure can do to one picket on the film: the box it stays in, and how far it moves
// in units of the smaller of its own width and a pixel.
struct PicketReach {
  Box2 box;
  double crossings = 0;
};

// nullopt for a picket behind the pinhole throughout (depth is linear in time, so behind at
// both ends is behind in between). In front throughout, the swept picket lies in the hull of
// its end positions, whose projection lies in the hull of the projected corners. Straddling the
// camera's plane, it can project anywhere: the whole film, and a motion estimated from the
// corners that stay in front, with a margin (tests check frames where this happens).
std::optional<PicketReach> picket_reach(const FenceDesc& fence, int index, const Camera& film,
                                        double open, double close) {
  const std::array<std::array<Vec3, 4>, 2> corners{picket_corners(fence, index, open),
                                                   picket_corners(fence, index, close)};
  const std::array<double, 2> times{open, close};
  std::array<std::array<bool, 4>, 2> front{};
  int in_front = 0;
  for (int e = 0; e < 2; ++e) {
    for (int k = 0; k < 4; ++k) {
      front[e][k] = film.orthographic() || film.depth(corners[e][k], times[e]) > near_distance;
      in_front += front[e][k];
    }
  }
  if (in_front == 0) return std::nullopt;
  auto project = [&](int e, int k) { return film.project(corners[e][k], times[e]); };
  double motion = 0;
  for (int k = 0; k < 4; ++k) {
    if (!front[0][k] || !front[1][k]) continue;
    const Point2 a = project(0, k), b = project(1, k);
    motion = std::max(motion, std::hypot(b.x - a.x, b.y - a.y));
  }
  if (in_front < 8) return PicketReach{{-1e300, -1e300, 1e300, 1e300}, motion + 64};
  PicketReach reach{{1e300, 1e300, -1e300, -1e300}, 0};
  double feature = 1;
  for (int e = 0; e < 2; ++e) {
    for (int k = 0; k < 4; ++k) {
      const Point2 p = project(e, k);
      reach.box = {std::min(reach.box.x0, p.x), std::min(reach.box.y0, p.y),
                   std::max(reach.box.x1, p.x), std::max(reach.box.y1, p.y)};
    }
    const Point2 a = project(e, 0), b = project(e, 1);  // the picket's bottom edge
    feature = std::min(feature, std::hypot(b.x - a.x, b.y - a.y));
  }
  reach.crossings = motion / std::max(feature, 1e-3);
  return reach;
}

// Spoke `index` of a wheel turned to `angle`, on the film.
std::array<Point2, 4> spoke_on_film(const WheelDesc& w, double angle, int index, const Camera& film,
                                    double time) {
  const double a = angle + two_pi * index / w.spokes;
  const double c = std::cos(a), s = std::sin(a), half = 0.5 * w.spoke_width;
  const double x0 = w.hub_radius, x1 = w.spoke_outer_x();
  auto at = [&](double x, double y) {
    return film.project({w.center_x + c * x - s * y, w.center_y + s * x + c * y, 0}, time);
  };
  return {at(x0, -half), at(x1, -half), at(x1, half), at(x0, half)};
}

double wrap_angle(double a) {
  a = std::fmod(a, two_pi);
  if (a > std::numbers::pi) a -= two_pi;
  if (a < -std::numbers::pi) a += two_pi;
  return a;
}

}  // namespace

std::string ExactRenderer::unsupported(const Scene& scene, const PixelFilter& filter) {
  if (filter.name() != "box") {
    return "the exact integrator integrates over the box filter's square only, not a " +
           filter.name() + " filter";
  }
  if (!scene.checkerboards.empty()) {
    return "a checkerboard to the horizon has no exact pixel areas here";
  }
  const bool pinhole = std::holds_alternative<PinholeProjection>(scene.camera.projection);
  if (pinhole && !scene.wheels.empty()) {
    return "wheels seen by a pinhole camera project to ellipses, which it does not integrate";
  }
  return "";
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
    throw InputError(scene.source + ": --integrator exact cannot render this: " + why +
                     ". For a reference, render it with many samples instead, e.g. "
                     "--pattern sobol --spp 65536");
  }
}

Image ExactRenderer::render(std::int64_t frame, FrameStats* stats) const {
  const auto start = std::chrono::steady_clock::now();
  const Camera film(scene_.camera, width_, height_);
  const auto [open, close] = shutter_.interval_of(frame, scene_.frame_duration());
  const double span = close - open;
  const bool instant = shutter_.instantaneous();
  const double camera_speed = length(scene_.camera.velocity);

  // Per picket, what it can do during the exposure, so pixels test only the pickets that can
  // reach them.
  std::vector<std::vector<std::optional<PicketReach>>> pickets(scene_.fences.size());
  for (std::size_t f = 0; f < scene_.fences.size(); ++f) {
    for (int i = 0; i < scene_.fences[f].pickets; ++i) {
      pickets[f].push_back(picket_reach(scene_.fences[f], i, film, open, close));
    }
  }

  Image image(width_, height_);
  tbb::parallel_for(0, height_, [&](int py) {
    std::vector<int> candidates;
    for (int px = 0; px < width_; ++px) {
      const Box2 pixel{px + 0.5 - radius_, py + 0.5 - radius_, px + 0.5 + radius_,
                       py + 0.5 + radius_};
      const double pixel_area = pixel.area();
      Color value = scene_.background;
      // Integrates coverage(t) over the exposure, weighted by the shutter's shape. `crossings`
      // is how far the part moves across the film during the exposure, in units of the smaller
      // of a pixel and the part's own width: the scale of the kinks in coverage(t). Panels of a
      // quarter of that: with half, five nodes could straddle an edge's entry and fit a
      // quadratic by chance (seen on the wagon wheel and the fence, off by 1.2e-5 at 1e-5).
      auto over_shutter = [&](auto&& coverage, double crossings, double tolerance) {
        if (instant) return coverage(open);
        const int panels = static_cast<int>(std::clamp(std::ceil(4 * crossings), 2.0, 32768.0));
        return integrate_adaptive(
            [&](double x) {
              const double d = shutter_.density(x);
              return d > 0 ? d * coverage(open + x * span) : 0.0;
            },
            0.0, 1.0, tolerance, panels);
      };
      auto add = [&](Color color, double area) {
        value += (color - scene_.background) * static_cast<float>(area);
      };

      for (const WheelDesc& w : scene_.wheels) {
        // Hub and rim look the same however the wheel turns; only a moving camera moves them.
        auto circles = [&](double t) {
          const Point2 c = film.project({w.center_x, w.center_y, 0}, t);
          const double s = film.pixels_per_unit();
          return std::array<double, 3>{disk_box_area(c.x, c.y, w.hub_radius * s, pixel),
                                       disk_box_area(c.x, c.y, w.radius * s, pixel),
                                       disk_box_area(c.x, c.y, w.rim_inner_radius() * s, pixel)};
        };
        if (camera_speed == 0) {
          const auto a = circles(open);
          add(w.hub_color, a[0] / pixel_area);
          add(w.rim_color, (a[1] - a[2]) / pixel_area);
        } else {
          const double motion = camera_speed * span * film.pixels_per_unit();
          auto hub = [&](double t) { return circles(t)[0]; };
          auto rim = [&](double t) {
            const auto a = circles(t);
            return a[1] - a[2];
          };
          add(w.hub_color, over_shutter(hub, motion, tolerance_) / pixel_area);
          add(w.rim_color, over_shutter(rim, motion, tolerance_) / pixel_area);
        }

        // Spokes: only those whose angle comes near the pixel's, as seen from the wheel centre.
        const Point2 centre = film.project({w.center_x, w.center_y, 0}, open);
        const double s = film.pixels_per_unit();
        const double camera_motion = camera_speed * span * s;
        const double dx = px + 0.5 - centre.x, dy = centre.y - (py + 0.5);  // y up, as in the world
        const double rho = std::hypot(dx, dy),
                     reach = radius_ * std::numbers::sqrt2 + camera_motion;
        // A spoke's farthest points are its outer corners, on the rim's inner circle: for a
        // wide spoke well beyond spoke_outer_x, its distance along the axis.
        if (rho - reach > w.rim_inner_radius() * s || rho + reach < w.hub_radius * s) continue;
        const double pixel_angle = std::atan2(dy, dx);
        const double nearest = std::max(rho - reach, 0.5 * w.spoke_width * s);
        const double window =
            (rho <= reach ? std::numbers::pi : std::asin(std::min(1.0, reach / rho))) +
            std::asin(std::min(1.0, 0.5 * w.spoke_width * s / nearest));
        const double spacing = two_pi / w.spokes;
        auto spokes = [&](double t) {
          const double angle = w.angle_at(t);
          double area = 0;
          if (window >= std::numbers::pi) {
            for (int i = 0; i < w.spokes; ++i) {
              const auto poly = spoke_on_film(w, angle, i, film, t);
              area += convex_polygon_box_area(poly, pixel);
            }
            return area;
          }
          // The spoke nearest the pixel's angle, then its neighbours while within the window.
          const double offset = wrap_angle(pixel_angle - angle);
          const int nearest_spoke = static_cast<int>(std::lround(offset / spacing));
          for (int step = 0; 2 * step <= w.spokes; ++step) {
            bool any = false;
            for (int sign : {1, -1}) {
              // Each spoke once: step 0, and the one opposite when the count is even.
              if (sign < 0 && (step == 0 || 2 * step == w.spokes)) continue;
              const int i = nearest_spoke + sign * step;
              if (std::abs(wrap_angle(offset - i * spacing)) > window) continue;
              any = true;
              const auto poly =
                  spoke_on_film(w, angle, ((i % w.spokes) + w.spokes) % w.spokes, film, t);
              area += convex_polygon_box_area(poly, pixel);
            }
            if (!any && step > 0) break;
          }
          return area;
        };
        const double fastest =
            std::max(std::abs(w.angular_speed_at(open)), std::abs(w.angular_speed_at(close)));
        const double motion = fastest * span * (rho + reach) + camera_motion;
        const double feature = std::min(1.0, w.spoke_width * s);
        add(w.spoke_color, over_shutter(spokes, motion / feature, tolerance_) / pixel_area);
      }

      for (std::size_t f = 0; f < scene_.fences.size(); ++f) {
        const FenceDesc& fence = scene_.fences[f];
        candidates.clear();
        for (int i = 0; i < fence.pickets; ++i) {
          if (!pickets[f][i]) continue;
          const Box2& b = pickets[f][i]->box;
          if (b.x1 <= pixel.x0 || b.x0 >= pixel.x1 || b.y1 <= pixel.y0 || b.y0 >= pixel.y1)
            continue;
          candidates.push_back(i);
        }
        // Coverage is additive, so each picket is integrated on its own scale (a distant one
        // is narrow but slow) with an even share of the pixel's tolerance.
        double area = 0;
        for (int i : candidates) {
          auto coverage = [&](double t) {
            std::array<Point2, 8> poly{};
            const std::size_t n = film_polygon(film, picket_corners(fence, i, t), t, poly);
            return convex_polygon_box_area(std::span<const Point2>(poly.data(), n), pixel);
          };
          area += over_shutter(coverage, pickets[f][i]->crossings,
                               tolerance_ / static_cast<double>(candidates.size()));
        }
        add(fence.color, area / pixel_area);
      }
      image.at(px, py) = value;
    }
  });
  if (stats) {
    *stats = {};
    stats->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return image;
}

}  // namespace shutter
