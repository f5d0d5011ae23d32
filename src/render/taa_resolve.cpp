#include "render/taa_resolve.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "core/bilinear.h"

namespace shutter {

namespace {

// YCoCg (Malvar and Sullivan 2003): luma and two chroma differences, in which the clamp box
// hugs a neighbourhood's colours more tightly than in RGB.
struct YCoCg {
  float y, co, cg;
};
YCoCg to_ycocg(const Color& c) {
  return {0.25f * c.r + 0.5f * c.g + 0.25f * c.b, 0.5f * c.r - 0.5f * c.b,
          -0.25f * c.r + 0.5f * c.g - 0.25f * c.b};
}
Color to_rgb(const YCoCg& c) {
  return {c.y + c.co - c.cg, c.y + c.cg, c.y - c.co - c.cg};
}

// The old history clamped to the box of the current 3x3 neighbourhood of (x, y).
Color clamped_to_neighbourhood(const Image& current, int x, int y, const Color& history) {
  YCoCg lo = to_ycocg(current.at(x, y)), hi = lo;
  for (int ny = std::max(0, y - 1); ny <= std::min(current.height() - 1, y + 1); ++ny) {
    for (int nx = std::max(0, x - 1); nx <= std::min(current.width() - 1, x + 1); ++nx) {
      const YCoCg c = to_ycocg(current.at(nx, ny));
      lo = {std::min(lo.y, c.y), std::min(lo.co, c.co), std::min(lo.cg, c.cg)};
      hi = {std::max(hi.y, c.y), std::max(hi.co, c.co), std::max(hi.cg, c.cg)};
    }
  }
  const YCoCg h = to_ycocg(history);
  return to_rgb({std::clamp(h.y, lo.y, hi.y), std::clamp(h.co, lo.co, hi.co),
                 std::clamp(h.cg, lo.cg, hi.cg)});
}

}  // namespace

Image taa_resolve(const Image& current, const Image& history, const PassMotion& motion,
                  double blend) {
  if (history.width() == 0) return current;
  Image out(current.width(), current.height());
  const auto keep = static_cast<float>(1 - blend);
  const auto take = static_cast<float>(blend);
  tbb::parallel_for(0, current.height(), [&](int y) {
    for (int x = 0; x < current.width(); ++x) {
      const Point2 back = motion.backward(x, y);
      const double hx = x + 0.5 + back.x, hy = y + 0.5 + back.y;
      if (!(hx >= 0 && hy >= 0 && hx <= current.width() && hy <= current.height())) {
        out.at(x, y) = current.at(x, y);
        continue;
      }
      const Color old = clamped_to_neighbourhood(current, x, y, bilinear(history, hx, hy));
      out.at(x, y) = current.at(x, y) * take + old * keep;
    }
  });
  return out;
}

}  // namespace shutter
