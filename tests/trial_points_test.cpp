#include "sampling/trial_points.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "sampling/pattern_factory.h"

namespace shutter {
namespace {

// A pattern that, as one that can fail does, places fewer points than asked in some pixels:
// the inner pattern's first n - 1 in every third.
class ShortOfPoints final : public BasicPattern {
 public:
  explicit ShortOfPoints(std::unique_ptr<Pattern> inner)
      : BasicPattern("short", 3, inner->traits()), inner_(std::move(inner)) {}
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override {
    const std::size_t placed = inner_->generate(key, out);
    return key % 3 == 0 ? placed - 1 : placed;
  }

 private:
  std::unique_ptr<Pattern> inner_;
};

std::vector<std::unique_ptr<Pattern>> fixed_patterns() {
  std::vector<std::unique_ptr<Pattern>> all;
  for (const std::string& name : patterns().names()) {
    for (const SpaceTime mode : {SpaceTime::Cube, SpaceTime::Padded}) {
      auto pattern = make_pattern({.name = name, .space_time = mode});
      if (!pattern->traits().follows_motion) all.push_back(std::move(pattern));
    }
  }
  all.push_back(std::make_unique<ShortOfPoints>(make_pattern({.name = "sobol"})));
  return all;
}

// Judged on points kept coordinate by coordinate, in lanes, every trial's squared error is the
// one judging the pattern's points afresh gives, to the bit: for every pattern whose points do
// not follow the motion, joint and padded, one bar and repeated ones, trials from an offset
// into the kept pixels, and pixels a pattern placed fewer points in than asked.
TEST(TrialPoints, JudgeEveryTrialAsThePatternsOwnPointsDo) {
  const MovingBar bars[] = {
      {.speed = 6, .width = 0.7, .size_spread = 0.5, .speed_spread = 0.5},
      {.speed = 2.5, .width = 0.3, .period = 0.9, .size_spread = 0.5, .speed_spread = 0.125},
      {.speed = 0, .width = 0.2, .period = 0.5}};
  constexpr int first = 40, count = 88;
  for (const auto& pattern : fixed_patterns()) {
    for (const std::size_t n : {4, 16, 64}) {
      const TrialPoints kept = fixed_trial_points(*pattern, n, first + count);
      for (const MovingBar& bar : bars) {
        const auto trials = draw_bars(bar, count, first);
        const auto fresh = moving_bar_squared_errors(*pattern, trials, n, first);
        const auto judged = moving_bar_squared_errors(kept, BarColumns(trials), first);
        ASSERT_EQ(judged.size(), fresh.size());
        for (std::size_t k = 0; k < fresh.size(); ++k) {
          ASSERT_EQ(judged[k], fresh[k])
              << pattern->name() << " n " << n << " period " << bar.period << " trial " << k;
        }
      }
    }
  }
}

}  // namespace
}  // namespace shutter
