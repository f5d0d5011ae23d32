#include "sampling/model_verdicts.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <numeric>
#include <span>

#include "core/mapped_allocator.h"
#include "sampling/octave_steps.h"

namespace shutter {

namespace {

// The bands of the motion's angle from the x axis (a heading's |cos| and |sin| fold it into the
// first quadrant) that the model tells apart: along x within a sixty-fourth of a right angle,
// then a sixteenth, near x, diagonal, and the same towards y. The narrow bands at the axes,
// because a lattice coordinate (Hammersley's i/n) integrates content moving along it far better
// than content moving a little across it, the more so the more points it has: at a thousand,
// a tilt of a few degrees already loses most of that.
constexpr double heading_bands[] = {0,
                                    std::numbers::pi / 128,
                                    std::numbers::pi / 32,
                                    std::numbers::pi / 8,
                                    3 * std::numbers::pi / 8,
                                    15 * std::numbers::pi / 32,
                                    63 * std::numbers::pi / 128,
                                    std::numbers::pi / 2};
constexpr int bands = static_cast<int>(std::size(heading_bands)) - 1;

// The band of a heading's |cos| hx and |sin| hy: an angle is at or past a band's start b
// where hy >= tan(b) hx, which spares every packet an arc tangent.
int heading_band(double hx, double hy) {
  static const auto starts = [] {
    std::array<double, bands> tangents{};
    for (int b = 1; b < bands; ++b) tangents[b] = std::tan(heading_bands[b]);
    return tangents;
  }();
  int band = 1;
  while (band < bands && hy >= starts[band] * hx) ++band;
  return band;
}

constexpr int none = -128;  // a still pixel's speed, one bar's period

// A model cell: the pixel's bar width, bar period and speed, each an exponent of its step, and
// its heading's band. Sizes and one bar's speed change the model's verdict slowly, so they
// take half-octave steps. A repeated bar's speed is kept as the periods it passes in the
// shutter, at eighth-octave steps, because the verdict can turn on that ratio (a bar moving a
// whole period in the shutter leaves every point's time average the same). Each cell's trials
// spread over its steps (MovingBar::size_spread, speed_spread).
struct ModelCell {
  int speed = none;   // one bar: the speed's exponent; repeated bars: the periods passing's
  int width = 0;      // from 1/8 to 64 domain widths
  int period = none;  // above the width's
  int heading = 0;    // 0: any angle; else the band from heading_bands[heading - 1]
  std::uint64_t key(std::size_t points) const;
  MovingBar bar() const;
};

const OctaveSteps<2> coarse;
const OctaveSteps<8> fine;

// In octaves: below a quarter of a domain a shutter, still, unless bars repeat closer and it
// is a quarter of their period (a far fence's pickets, a few to a pixel, pass whole periods
// while moving a fraction of a pixel); speeds from 64; widths from 1/64 to 64 domains (a bar
// wider than the domain still matters by how long it covers a point, its width over its
// speed); periods beyond 1.5 times 64, one bar.
constexpr int still_below = -2, fastest = 6, narrowest = -6, widest = 6, longest_period = 6;

ModelCell model_cell(const PixelMotion& motion) {
  ModelCell cell;
  cell.width = std::clamp(coarse.exponent_of(motion.bar_width), coarse.per_octave * narrowest,
                          coarse.per_octave * widest);
  // Bars repeat in the model only where a second one can meet the domain during the shutter
  // (its extent along any normal is at most √2): farther apart, the pixel sees one bar, and
  // the cell need not follow the spacing (a wheel's spokes far from its hub, whose spacing and
  // speed both grow with the radius, would otherwise make new cells as the wheel speeds up).
  const double reach = std::numbers::sqrt2 + motion.bar_width + motion.fastest;
  if (motion.bar_period > 0 && motion.bar_period < reach &&
      motion.bar_period < 1.5 * std::exp2(longest_period)) {
    cell.period = std::max(coarse.exponent_of(motion.bar_period), cell.width + 1);
  }
  const bool passes_periods =
      cell.period != none && at_least_octaves<still_below>(motion.fastest / motion.bar_period);
  if (motion.fastest > 0 && (at_least_octaves<still_below>(motion.fastest) || passes_periods)) {
    const double speed = std::min(motion.fastest, std::exp2(fastest));
    cell.speed = cell.period == none ? coarse.exponent_of(speed)
                                     : fine.exponent_of(speed / motion.bar_period);
  }
  if (motion.heading_known) cell.heading = heading_band(motion.heading_x, motion.heading_y);
  return cell;
}

std::uint64_t ModelCell::key(std::size_t points) const {
  // Each exponent offset into a byte of its own.
  auto byte = [](int exponent) { return static_cast<std::uint64_t>(exponent - none); };
  return (points << 32) | (byte(speed) << 24) | (byte(width) << 16) | (byte(period) << 8) |
         static_cast<std::uint64_t>(heading);
}

MovingBar ModelCell::bar() const {
  const bool repeated = period != none;
  MovingBar bar{.width = coarse.value_of(width),
                .period = repeated ? coarse.value_of(period) : 0.0,
                .size_spread = coarse.spread(),
                .speed_spread = repeated ? fine.spread() : coarse.spread()};
  if (speed != none) {
    bar.speed = repeated ? bar.period * fine.value_of(speed) : coarse.value_of(speed);
  }
  if (heading > 0) {
    bar.angle_min = heading_bands[heading - 1];
    bar.angle_max = heading_bands[heading];
  }
  return bar;
}

// The draws of every trial of the cells of one heading band that repeat or do not: the same in
// all of them (TrialDraw), so drawn once a run. Each kind is kept in a mapping of its own
// (core/mapped_allocator.h).
std::span<const TrialDraw> shared_draws(const ModelCell& cell) {
  struct Kind {
    std::once_flag drawn;
    std::vector<TrialDraw, MappedAllocator<TrialDraw>> draws;
  };
  static std::array<Kind, 2 * (bands + 1)> kinds;
  Kind& kind = kinds[2 * cell.heading + (cell.period != none ? 1 : 0)];
  std::call_once(kind.drawn, [&] {
    const auto draws = draw_trials(cell.bar(), ModelVerdicts::model_trials);
    kind.draws.assign(draws.begin(), draws.end());
  });
  return kind.draws;
}

// The model's points for n: n itself, at most 4096 (beyond, the decision at 4096).
std::size_t model_points(std::size_t n) {
  return std::min<std::size_t>(n, 4096);
}

// Whether candidate `behind` trails `leader` by three standard errors of their paired
// difference in squared error, over the trials both were judged on.
bool clearly_behind(const std::vector<double>& leader, const std::vector<double>& behind) {
  double sum = 0, squares = 0;
  for (std::size_t k = 0; k < leader.size(); ++k) {
    const double d = behind[k] - leader[k];
    sum += d;
    squares += d * d;
  }
  const auto judged = static_cast<double>(leader.size());
  const double mean = sum / judged, variance = squares / judged - mean * mean;
  return mean > 0 && mean * mean * judged > 9 * variance;
}

}  // namespace

// The most points a candidate's trials are kept for, per n: 1.5 MB each.
constexpr std::size_t kept_trial_points = std::size_t{1} << 16;

ModelVerdicts::ModelVerdicts(std::vector<const Pattern*> candidates)
    : candidates_(std::move(candidates)),
      id_(next_id()),
      trial_points_(1, [this](std::size_t n, std::uint64_t) {
        std::vector<TrialPoints> each;
        for (const Pattern* c : candidates_) {
          const bool kept = !c->traits().follows_motion && n * model_trials <= kept_trial_points;
          each.push_back(kept ? fixed_trial_points(*c, n, model_trials) : TrialPoints{});
        }
        return each;
      }) {}

std::uint64_t ModelVerdicts::next_id() {
  static std::atomic<std::uint64_t> count{0};
  return ++count;
}

MovingBar ModelVerdicts::model_bar(const PixelMotion& motion) {
  return model_cell(motion).bar();
}

std::size_t ModelVerdicts::best(std::size_t n, const PixelMotion& motion) const {
  const ModelCell cell = model_cell(motion);
  const std::size_t points = model_points(n);
  const std::uint64_t key = cell.key(points);
  // Neighbouring packets mostly fall in one cell: the thread's last answer spares the map's
  // hashing. By instance id, not address, which a later instance could reuse.
  thread_local struct {
    std::uint64_t owner = 0, key = 0;
    std::size_t winner = 0;
  } last;
  if (last.owner == id_ && last.key == key) return last.winner;
  std::size_t winner;
  if (const auto it = verdicts_.find(key); it != verdicts_.end()) {
    winner = it->second;
  } else {
    // Two threads asking at once both measure, on the same fixed trials, and find the same.
    winner = measure(points, cell.bar(), shared_draws(cell));
    verdicts_.emplace(key, winner);
  }
  last = {id_, key, winner};
  return winner;
}

std::size_t ModelVerdicts::measure(std::size_t points, const MovingBar& bar,
                                   std::span<const TrialDraw> draws) const {
  // A race: the trials come in rounds, and from the second round on a candidate three standard
  // errors behind the leader is out. It ends when one is left or at the last trial, with the
  // leader of those left: a clear cell costs two rounds, and each round after judges only the
  // candidates still close.
  constexpr int round = 128;
  std::vector<std::vector<double>> errors(candidates_.size());
  std::vector<double> totals(candidates_.size(), 0.0);  // each candidate's errors, summed in order
  std::vector<std::size_t> racing(candidates_.size());
  std::iota(racing.begin(), racing.end(), std::size_t{0});
  const std::vector<TrialPoints>& drawn = trial_points_.get(points).front();
  std::size_t leader = 0;
  for (int judged = 0; judged < model_trials && racing.size() > 1;) {
    const int count = std::min(round, model_trials - judged);
    const auto bars = draw_bars(
        bar, draws.subspan(static_cast<std::size_t>(judged), static_cast<std::size_t>(count)));
    const BarColumns columns(bars);
    for (const std::size_t c : racing) {
      const auto e = drawn[c].n == points
                         ? moving_bar_squared_errors(drawn[c], columns, judged)
                         : moving_bar_squared_errors(*candidates_[c], bars, points, judged);
      for (const double squared : e) totals[c] += squared;
      errors[c].insert(errors[c].end(), e.begin(), e.end());
    }
    judged += count;
    leader = *std::ranges::min_element(racing, {}, [&](std::size_t c) { return totals[c]; });
    if (judged < 2 * round) continue;
    std::erase_if(racing, [&](std::size_t c) { return clearly_behind(errors[leader], errors[c]); });
  }
  return leader;
}

}  // namespace shutter
