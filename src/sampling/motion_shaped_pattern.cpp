#include "sampling/motion_shaped_pattern.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>

namespace shutter {

namespace {

// The bands of the motion's angle from the x axis (a heading's |cos| and |sin| fold it into the
// first quadrant) that the model tells apart: along x, diagonal, along y.
constexpr double heading_bands[] = {0, std::numbers::pi / 8, 3 * std::numbers::pi / 8,
                                    std::numbers::pi / 2};

constexpr int none = -128;  // a still pixel's speed, one bar's period

// A model cell: the pixel's speed, bar width and bar period, each rounded to a power of
// 2^(1/8) (its exponent here), and its heading's band. Fine steps, because what the model
// finds can turn on the ratio of speed to period (a bar moving a whole period in the shutter
// leaves every point's time average the same).
struct ModelCell {
  int speed = none;   // from a quarter of a domain a shutter to 64
  int width = 0;      // from 1/8 to 2 domain widths
  int period = none;  // above the width's
  int heading = 0;    // 0: any angle; else the band from heading_bands[heading - 1]
  std::uint64_t key(std::size_t points) const;
  MovingBar bar() const;
};

constexpr int steps_per_octave = 8;
constexpr int still_below = -2 * steps_per_octave, fastest = 6 * steps_per_octave;
constexpr int narrowest = -3 * steps_per_octave, widest = steps_per_octave;
constexpr int longest_period = 6 * steps_per_octave;  // beyond 1.5 times it, one bar

int exponent_of(double v) {
  return static_cast<int>(std::lround(steps_per_octave * std::log2(v)));
}
double value_of(int exponent) {
  return std::exp2(static_cast<double>(exponent) / steps_per_octave);
}

ModelCell model_cell(const PixelMotion& motion) {
  ModelCell cell;
  if (motion.fastest > 0) {
    const int speed = exponent_of(motion.fastest);
    if (speed >= still_below) cell.speed = std::min(speed, fastest);
  }
  cell.width = std::clamp(exponent_of(motion.bar_width), narrowest, widest);
  if (motion.bar_period > 0 && motion.bar_period < 1.5 * value_of(longest_period)) {
    cell.period = std::max(exponent_of(motion.bar_period), cell.width + 1);
  }
  if (motion.heading_known) {
    const double angle = std::atan2(motion.heading_y, motion.heading_x);
    cell.heading = angle < heading_bands[1] ? 1 : angle < heading_bands[2] ? 2 : 3;
  }
  return cell;
}

std::uint64_t ModelCell::key(std::size_t points) const {
  // Each exponent offset into a byte of its own.
  auto byte = [](int exponent) { return static_cast<std::uint64_t>(exponent - none); };
  return (points << 32) | (byte(speed) << 24) | (byte(width) << 16) | (byte(period) << 8) |
         static_cast<std::uint64_t>(heading);
}

MovingBar ModelCell::bar() const {
  MovingBar bar{.speed = speed == none ? 0.0 : value_of(speed),
                .width = value_of(width),
                .period = period == none ? 0.0 : value_of(period)};
  if (heading > 0) {
    bar.angle_min = heading_bands[heading - 1];
    bar.angle_max = heading_bands[heading];
  }
  return bar;
}

// The model's points and trials for n: enough trials for a decision at small n, fewer at large
// n so that the points judged stay at most about 2^18 a cell, and n itself at most 4096 (beyond, the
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
      shapes_(joint_->traits().shapes_to_motion) {}

MovingBar MotionShapedPattern::model_bar(const PixelMotion& motion) {
  return model_cell(motion).bar();
}

bool MotionShapedPattern::joint_wins(std::size_t n, const PixelMotion& motion) const {
  const ModelCell cell = model_cell(motion);
  const std::size_t points = model_points(n);
  const std::uint64_t key = cell.key(points);
  {
    std::shared_lock lock(cells_mutex_);
    if (const auto it = joint_wins_.find(key); it != joint_wins_.end()) return it->second;
  }
  // Outside the lock: two threads asking at once both measure, on the same fixed trials, and
  // find the same. The trials come in rounds, ending once the two estimates' paired difference
  // in squared error is three standard errors from 0: a clear cell costs two rounds, a close
  // one all its trials (where either choice is about as good).
  const MovingBar bar = cell.bar();
  constexpr int round = 128;
  const int trials = model_trials(n);
  double sum = 0, squares = 0;
  for (int judged = 0; judged < trials;) {
    const int count = std::min(round, trials - judged);
    const auto bars = draw_bars(bar, count, judged);
    const auto joint = moving_bar_squared_errors(*joint_, bar, bars, points, judged);
    const auto padded = moving_bar_squared_errors(*padded_, bar, bars, points, judged);
    for (int k = 0; k < count; ++k) {
      const double d = joint[k] - padded[k];
      sum += d;
      squares += d * d;
    }
    judged += count;
    const double mean = sum / judged, variance = squares / judged - mean * mean;
    if (judged >= 2 * round && mean * mean * judged > 9 * variance) break;
  }
  const bool wins = sum <= 0;
  std::unique_lock lock(cells_mutex_);
  joint_wins_.emplace(key, wins);
  return wins;
}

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
  return joint_wins(n, motion) ? Shape::Joint : Shape::Padded;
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
