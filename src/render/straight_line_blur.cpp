#include "render/straight_line_blur.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/bilinear.h"
#include "core/hash.h"
#include "core/split_mix64.h"

namespace shutter {

namespace {

constexpr int tile_side = 16;
// The most fixed-point steps a search takes after its start: one that has not settled by then
// is judged by how near its last step lands.
constexpr int solver_steps = 3;
// Instants per pixel that the fastest surface around a pixel crosses during the shutter: the
// midpoint rule over the bilinear image then stays below the image's own error on a
// translating edge. Up to max_even_instants of them; a faster blur takes sparse_instants,
// each pixel shifting them by an offset of its own within their strata, so that a pixel's work
// stays bounded however fast the scene (McGuire et al. take 15 taps) and the blur shows fine
// noise rather than copies.
constexpr double instants_per_pixel = 4;
constexpr int max_even_instants = 256, sparse_instants = 64;
// Below this half-extent (pixels) nothing around a pixel moves visibly: it stays sharp.
constexpr double still = 1e-3;

double squared_length(Point2 p) {
  return p.x * p.x + p.y * p.y;
}

// The blur half-extents h = velocity × half_exposure, and per pixel the longest of them within
// reach: over the tiles as far as any of them goes (McGuire et al. 2012 take 3x3 tiles of the
// longest extent's size; reaching by whole tiles of a fixed size is the same bound, finer).
class HalfExtents {
 public:
  HalfExtents(const PassMotion& motion, double half_exposure)
      : motion_(motion), half_exposure_(half_exposure) {
    tiles_x_ = (motion.width() + tile_side - 1) / tile_side;
    tiles_y_ = (motion.height() + tile_side - 1) / tile_side;
    std::vector<Point2> tile_max(static_cast<std::size_t>(tiles_x_) * tiles_y_);
    double longest = 0;
    for (int y = 0; y < motion.height(); ++y) {
      for (int x = 0; x < motion.width(); ++x) {
        const Point2 h = at(x, y);
        Point2& t = tile_max[static_cast<std::size_t>(y / tile_side) * tiles_x_ + x / tile_side];
        if (squared_length(h) > squared_length(t)) t = h;
        longest = std::max(longest, squared_length(h));
      }
    }
    const int reach = static_cast<int>(std::ceil(std::sqrt(longest) / tile_side));
    reach_max_.resize(tile_max.size());
    for (int ty = 0; ty < tiles_y_; ++ty) {
      for (int tx = 0; tx < tiles_x_; ++tx) {
        Point2 best;
        for (int ny = std::max(0, ty - reach); ny <= std::min(tiles_y_ - 1, ty + reach); ++ny) {
          for (int nx = std::max(0, tx - reach); nx <= std::min(tiles_x_ - 1, tx + reach); ++nx) {
            const Point2 t = tile_max[static_cast<std::size_t>(ny) * tiles_x_ + nx];
            if (squared_length(t) > squared_length(best)) best = t;
          }
        }
        reach_max_[static_cast<std::size_t>(ty) * tiles_x_ + tx] = best;
      }
    }
  }

  Point2 at(int x, int y) const {
    const Point2 v = motion_.velocity(x, y);
    return {v.x * half_exposure_, v.y * half_exposure_};
  }
  Point2 longest_near(int x, int y) const {
    return reach_max_[static_cast<std::size_t>(y / tile_side) * tiles_x_ + x / tile_side];
  }

 private:
  const PassMotion& motion_;
  double half_exposure_;
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<Point2> reach_max_;
};

// The pixel under film position p, clamped to the image.
struct PixelIndex {
  int x, y;
};
// PassMotion bounds every vector by a few film sizes, so that q stays far inside int's range.
PixelIndex pixel_under(Point2 p, int width, int height) {
  return {std::clamp(static_cast<int>(std::floor(p.x)), 0, width - 1),
          std::clamp(static_cast<int>(std::floor(p.y)), 0, height - 1)};
}

struct Arrival {
  Point2 from;   // where the sharp frame shows the surface
  float depth;   // the surface's
  bool arrives;  // whether it lies over the pixel's centre at the instant
  // The farthest surface the search passed: what the pixel shows if nothing arrives.
  Point2 behind;
  float behind_depth;
};

// The surface that lies over film position x at instant s, searched from `start`. A step that
// stays in its pixel has found the fixed point: the next would read the same motion.
Arrival arrival_at(const HalfExtents& extents, const PassMotion& motion, Point2 x, double s,
                   Point2 start) {
  Point2 q = start;
  PixelIndex p = pixel_under(q, motion.width(), motion.height());
  Arrival a{.behind = q, .behind_depth = -1};
  for (int step = 0;; ++step) {
    const float depth = motion.depth(p.x, p.y);
    if (depth > a.behind_depth) {
      a.behind = q;
      a.behind_depth = depth;
    }
    const Point2 h = extents.at(p.x, p.y);
    const Point2 next{x.x - h.x * s, x.y - h.y * s};
    const PixelIndex next_pixel = pixel_under(next, motion.width(), motion.height());
    const bool settled = next_pixel.x == p.x && next_pixel.y == p.y;
    if (settled || step == solver_steps) {
      a.from = settled ? next : q;
      a.depth = depth;
      a.arrives = settled || (std::abs(next.x - q.x) <= 0.5 && std::abs(next.y - q.y) <= 0.5);
      return a;
    }
    q = next;
    p = next_pixel;
  }
}

Color blurred_pixel(const Image& sharp, const HalfExtents& extents, const PassMotion& motion,
                    int px, int py) {
  const Point2 fastest = extents.longest_near(px, py);
  const double reach = std::sqrt(squared_length(fastest));
  if (reach < still) return sharp.at(px, py);
  const int wanted = static_cast<int>(std::ceil(2 * reach * instants_per_pixel));
  const bool sparse = wanted > max_even_instants;
  const int instants = sparse ? sparse_instants : std::max(wanted, 2);
  const double offset = sparse ? SplitMix64(pixel_key(0, 0, px, py)).next_double() : 0.5;
  const Point2 x{px + 0.5, py + 0.5};
  const Point2 own = extents.at(px, py);
  const float own_depth = motion.depth(px, py);
  const Arrival staying{
      .from = x, .depth = own_depth, .arrives = false, .behind = x, .behind_depth = own_depth};
  const double own_to_fastest = std::sqrt(squared_length({fastest.x - own.x, fastest.y - own.y}));
  Color sum;
  for (int i = 0; i < instants; ++i) {
    const double s = -1 + 2 * (i + offset) / static_cast<double>(instants);
    // The pixel's own surface, if it has not yet left the pixel's centre.
    Arrival found[3] = {staying, staying, staying};
    found[0].arrives = std::abs(own.x * s) <= 0.5 && std::abs(own.y * s) <= 0.5;
    // What moves as the pixel's own surface does, from where it would start; a surface that
    // stands still is there already.
    if (own.x != 0 || own.y != 0) {
      found[1] = arrival_at(extents, motion, x, s, {x.x - own.x * s, x.y - own.y * s});
    }
    int count = 2;
    // The fastest surface around, unless it starts in the same pixel as the own one.
    if (own_to_fastest * std::abs(s) > 0.5) {
      found[count++] =
          arrival_at(extents, motion, x, s, {x.x - fastest.x * s, x.y - fastest.y * s});
    }
    const Arrival* nearest = nullptr;
    const Arrival* farthest = &found[0];
    for (int k = 0; k < count; ++k) {
      const Arrival& a = found[k];
      if (a.arrives && (!nearest || a.depth < nearest->depth)) nearest = &a;
      if (a.behind_depth > farthest->behind_depth) farthest = &a;
    }
    const Point2 shown = nearest ? nearest->from : farthest->behind;
    sum += bilinear(sharp, shown.x, shown.y);
  }
  return sum * static_cast<float>(1.0 / instants);
}

}  // namespace

Image straight_line_blur(const Image& sharp, const PassMotion& motion, double half_exposure) {
  const HalfExtents extents(motion, half_exposure);
  Image out(sharp.width(), sharp.height());
  tbb::parallel_for(0, sharp.height(), [&](int y) {
    for (int x = 0; x < sharp.width(); ++x) {
      out.at(x, y) = blurred_pixel(sharp, extents, motion, x, y);
    }
  });
  return out;
}

}  // namespace shutter
