// The fence's exact coverage: each picket a convex quadrilateral on the film (clipped at the
// pinhole's near plane), its area inside the pixel integrated over the exposure.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "objects/fence.h"
#include "render/exact_frame.h"

namespace shutter {

namespace {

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

std::array<Vec3, 4> picket_corners(const Fence& f, int index, double time) {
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
std::optional<PicketReach> picket_reach(const Fence& fence, int index, const Camera& film,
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

class FenceCoverage final : public ExactCoverage {
 public:
  // Per picket, what it can do during the exposure, so pixels test only the pickets that can
  // reach them.
  FenceCoverage(const Fence& fence, const ExactFrame& frame) : fence_(fence), f_(frame) {
    // Reach while any line is exposed; crossings during one line's exposure, a share of it.
    const double swept = frame.last_close() - frame.open;
    const double share = swept > 0 ? frame.span() / swept : 1;
    for (int i = 0; i < fence.pickets; ++i) {
      reach_.push_back(picket_reach(fence, i, frame.film, frame.open, frame.last_close()));
      if (reach_.back()) reach_.back()->crossings *= share;
    }
  }

  void add(const FilmPixel& pixel, ExactValue& value) const override {
    const Box2& box = pixel.box;
    const std::vector<int>& candidates = candidates_for(box);
    // Coverage is additive, so each picket is integrated on its own scale (a distant one is
    // narrow but slow) with an even share of the pixel's tolerance.
    double area = 0;
    for (int i : candidates) {
      auto coverage = [&](double t) {
        std::array<Point2, 8> poly{};
        const std::size_t n = film_polygon(f_.film, picket_corners(fence_, i, t), t, poly);
        return convex_polygon_box_area(std::span<const Point2>(poly.data(), n), box);
      };
      area += f_.over_shutter(coverage, pixel.delay, reach_[i]->crossings,
                              f_.tolerance / static_cast<double>(candidates.size()));
    }
    f_.add(value, "pickets", fence_.color, area / pixel.area);
  }

  double work(const FilmPixel& pixel) const override {
    double evaluations = 0;
    for (int i : candidates_for(pixel.box)) {
      evaluations += f_.fewest_evaluations(reach_[i]->crossings);
    }
    return evaluations;
  }

  FilmFootprint footprint() const override {
    FilmFootprint regions;
    for (const auto& reach : reach_) {
      if (reach) regions.push_back({.box = reach->box});
    }
    return regions;
  }

 private:
  // The pickets that can reach the box during the exposure, in a list kept per thread from
  // pixel to pixel: no allocation per pixel. Valid until the thread's next call.
  const std::vector<int>& candidates_for(const Box2& box) const {
    thread_local std::vector<int> candidates;
    candidates.clear();
    for (int i = 0; i < fence_.pickets; ++i) {
      if (!reach_[i]) continue;
      const Box2& b = reach_[i]->box;
      if (b.x1 <= box.x0 || b.x0 >= box.x1 || b.y1 <= box.y0 || b.y0 >= box.y1) continue;
      candidates.push_back(i);
    }
    return candidates;
  }

  const Fence& fence_;
  const ExactFrame& f_;
  std::vector<std::optional<PicketReach>> reach_;
};

}  // namespace

std::unique_ptr<ExactCoverage> Fence::exact(const ExactFrame& frame) const {
  return std::make_unique<FenceCoverage>(*this, frame);
}

}  // namespace shutter
