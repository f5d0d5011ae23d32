#include "render/pass_motion.h"

#include <algorithm>

#include "core/dcheck.h"

namespace shutter {

namespace {

// Depths this close count as one surface, so that dilation picks by speed among them.
constexpr float same_depth = 1e-4f;

float squared_speed(const MotionVector& m) {
  const float u = m.forward_u - m.backward_u, v = m.forward_v - m.backward_v;
  return u * u + v * v;
}

// Whether neighbour (depth d, vectors m) is a better source of motion than the best so far.
bool nearer_or_faster(float d, const MotionVector& m, float best_d, const MotionVector& best_m) {
  const float tie = same_depth * std::max(1.0f, std::min(d, best_d));
  if (d < best_d - tie) return true;
  if (d > best_d + tie) return false;
  return squared_speed(m) > squared_speed(best_m);
}

// A motion across many films is as good as infinite to the image-space methods, and bounding
// it keeps every position they derive from it far inside int's range; NaN moves nowhere.
float bounded(float pixels, float limit) {
  return pixels > -limit ? (pixels < limit ? pixels : limit) : (pixels <= -limit ? -limit : 0);
}

// The motion of the surfaces a pixel shows: its vectors over the share they cover, bounded.
MotionVector surface_motion(const MotionVector& v, const MatteRanks& ranks, float limit) {
  float covered = 0;
  for (const PartShare& share : ranks) covered += share.coverage;
  if (!(covered > 1e-3f)) return {};
  const float scale = 1 / std::min(covered, 1.0f);
  return {bounded(v.forward_u * scale, limit), bounded(v.forward_v * scale, limit),
          bounded(v.backward_u * scale, limit), bounded(v.backward_v * scale, limit)};
}

}  // namespace

PassMotion::PassMotion(const FramePasses& passes, int width, int height)
    : width_(width), height_(height) {
  const auto pixels = static_cast<std::size_t>(width) * height;
  SHUTTER_DCHECK(passes.vectors.size() == pixels && passes.depth.size() == pixels &&
                 passes.mattes.size() == pixels);
  std::vector<MotionVector> surface(pixels);
  const float limit = 8.0f * static_cast<float>(std::max(width, height));
  for (std::size_t i = 0; i < pixels; ++i) {
    surface[i] = surface_motion(passes.vectors[i], passes.mattes[i], limit);
  }
  vectors_.resize(pixels);
  depth_.resize(pixels);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::size_t best = index(x, y);
      for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1); ++ny) {
        for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) {
          const std::size_t n = index(nx, ny);
          if (nearer_or_faster(passes.depth[n], surface[n], passes.depth[best], surface[best])) {
            best = n;
          }
        }
      }
      vectors_[index(x, y)] = surface[best];
      depth_[index(x, y)] = passes.depth[best];
    }
  }
}

Point2 PassMotion::velocity(int x, int y) const {
  const MotionVector& m = vectors_[index(x, y)];
  // The passes' +v is up; the film's y is down.
  return {0.5 * (m.forward_u - m.backward_u), -0.5 * (m.forward_v - m.backward_v)};
}

Point2 PassMotion::backward(int x, int y) const {
  const MotionVector& m = vectors_[index(x, y)];
  return {m.backward_u, -static_cast<double>(m.backward_v)};
}

}  // namespace shutter
