#include "sampling/motion_shaped_pattern.h"

#include <algorithm>
#include <cmath>

#include "sampling/moving_bar.h"

namespace shutter {

namespace {

// The model speed nearest `speed` in ratio (0 below a quarter).
std::size_t model_speed_index(double speed) {
  constexpr std::size_t last = std::size(MotionShapedPattern::model_speeds) - 1;
  if (speed < 0.25) return 0;
  const double steps = std::round(std::log2(speed)) + 2;  // 0.5 is the second
  return static_cast<std::size_t>(std::clamp(steps, 1.0, static_cast<double>(last)));
}

// The model's points and trials for n: enough trials for a decision at small n, fewer at large
// n so that the points judged stay about 2^18 a speed, and n itself at most 4096 (beyond, the
// decision at 4096).
std::size_t model_points(std::size_t n) {
  return std::min<std::size_t>(n, 4096);
}
int model_trials(std::size_t n) {
  return static_cast<int>(
      std::clamp<std::size_t>((std::size_t{1} << 18) / model_points(n), 128, 1024));
}

}  // namespace

MotionShapedPattern::MotionShapedPattern(std::unique_ptr<Pattern> joint,
                                         std::unique_ptr<Pattern> padded)
    : joint_(std::move(joint)),
      padded_(std::move(padded)),
      shapes_(joint_->traits().shapes_to_motion),
      joint_wins_(1, [this](std::size_t n, std::uint64_t) {
        std::vector<std::uint8_t> wins;
        const std::size_t points = model_points(n);
        for (const double speed : model_speeds) {
          const MovingBar bar{.speed = speed};
          const auto trials = draw_bars(bar, model_trials(n));
          wins.push_back(moving_bar_mse(*joint_, bar, trials, points) <=
                         moving_bar_mse(*padded_, bar, trials, points));
        }
        return wins;
      }) {}

PatternTraits MotionShapedPattern::traits() const {
  // generate() gives the joint points, so their prefixes are the joint pattern's; a moving
  // pixel may get either construction's, so it may fail or refuse where either does.
  PatternTraits t = joint_->traits();
  const PatternTraits p = padded_->traits();
  t.can_fail = t.can_fail || p.can_fail;
  t.follows_motion = true;
  t.max_points = std::min(t.max_points, p.max_points);
  return t;
}

MotionShapedPattern::Shape MotionShapedPattern::shape_for(std::size_t n,
                                                          const PixelMotion& motion) const {
  if (shapes_) return motion.mixed() ? Shape::Padded : Shape::Shaped;
  const auto& wins = joint_wins_.get(n).front();
  return wins[model_speed_index(motion.fastest)] ? Shape::Joint : Shape::Padded;
}

std::size_t MotionShapedPattern::generate_moving(std::uint64_t key, const PixelMotion& motion,
                                                 std::span<SamplePoint> out) const {
  switch (shape_for(out.size(), motion)) {
    case Shape::Joint:
      return joint_->generate(key, out);
    case Shape::Shaped:
      return joint_->generate_moving(key, motion, out);
    case Shape::Padded:
      return padded_->generate(key, out);
  }
  return 0;
}

void MotionShapedPattern::generate_moving_pixels(std::span<const std::uint64_t> keys,
                                                 std::span<const PixelMotion> motions,
                                                 std::span<SamplePoint> out,
                                                 std::span<std::size_t> placed) const {
  if (keys.empty()) return;
  const std::size_t n = out.size() / keys.size();
  // Pixels that move alike (a packet, as the renderer asks) go to one construction at once.
  if (std::ranges::all_of(motions, [&](const PixelMotion& m) { return m == motions[0]; })) {
    switch (shape_for(n, motions[0])) {
      case Shape::Joint:
        return joint_->generate_pixels(keys, out, placed);
      case Shape::Shaped:
        return joint_->generate_shaped_pixels(keys, motions[0], out, placed);
      case Shape::Padded:
        return padded_->generate_pixels(keys, out, placed);
    }
  }
  for (std::size_t p = 0; p < keys.size(); ++p) {
    placed[p] = generate_moving(keys[p], motions[p], out.subspan(p * n, n));
  }
}

}  // namespace shutter
