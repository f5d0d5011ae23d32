#include "sampling/pattern_factory.h"

#include "core/error.h"
#include "sampling/auto_pattern.h"
#include "sampling/designed_patterns.h"
#include "sampling/low_discrepancy_patterns.h"
#include "sampling/motion_shaped_pattern.h"
#include "sampling/multi_jittered_pattern.h"
#include "sampling/n_rooks_pattern.h"
#include "sampling/padded_pattern.h"
#include "sampling/random_pattern.h"
#include "sampling/stratified_pattern.h"

namespace shutter {

namespace {

Randomization randomization(const PatternSpec& spec) {
  return spec.randomized ? Randomization::ToroidalShift : Randomization::None;
}

std::unique_ptr<Pattern> make_semi_jittered(const PatternSpec& spec, int dims) {
  if (!(spec.jitter_extent > 0 && spec.jitter_extent < 1)) {
    throw InputError("semi-jittered: the jitter extent must be between 0 and 1 (exclusive)");
  }
  return std::make_unique<StratifiedPattern>(spec.name, dims, spec.jitter_extent);
}

std::unique_ptr<Pattern> make_poisson_disk(const PatternSpec& spec, int dims) {
  if (!(spec.poisson_radius > 0 && spec.poisson_radius <= 1)) {
    throw InputError("poisson-disk: the relative radius must be in (0, 1]");
  }
  if (!(spec.poisson_time_scale > 0 && spec.poisson_time_scale <= 100)) {
    throw InputError("poisson-disk: the time scale must be in (0, 100]");
  }
  return std::make_unique<PoissonDiskPattern>(dims, spec.poisson_radius, spec.poisson_time_scale,
                                              randomization(spec));
}

std::unique_ptr<Pattern> make_best_candidate(const PatternSpec& spec, int dims) {
  if (spec.best_candidate_quality < 1 || spec.best_candidate_quality > 1000) {
    throw InputError("best-candidate: the quality factor must be from 1 to 1000");
  }
  return std::make_unique<BestCandidatePattern>(dims, spec.best_candidate_quality,
                                                randomization(spec));
}

// A construction that takes only its dimension and whether to randomise its set.
template <std::unique_ptr<Pattern> (*construct)(int, bool)>
std::unique_ptr<Pattern> constructed(const PatternSpec& spec, int dims) {
  return construct(dims, spec.randomized);
}

// The stratified patterns without a parameter: no jitter, and jitter over the whole stratum.
std::unique_ptr<Pattern> make_regular(const PatternSpec& spec, int dims) {
  return std::make_unique<StratifiedPattern>(spec.name, dims, 0.0);
}

std::unique_ptr<Pattern> make_jittered(const PatternSpec& spec, int dims) {
  return std::make_unique<StratifiedPattern>(spec.name, dims, 1.0);
}

template <class P>
std::unique_ptr<Pattern> plain(const PatternSpec&, int dims) {
  return std::make_unique<P>(dims);
}

// auto: Sobol' in every mode but motion, where a moving pixel may take Hammersley's or
// Halton's points, and any of the three's joint or padded ones.
std::unique_ptr<Pattern> make_auto_motion_shaped(const PatternSpec& spec) {
  std::vector<std::unique_ptr<Pattern>> candidates;
  for (const char* name : {"sobol", "hammersley", "halton"}) {
    for (const SpaceTime mode : {SpaceTime::Cube, SpaceTime::Padded}) {
      PatternSpec candidate = spec;
      candidate.name = name;
      candidate.space_time = mode;
      candidates.push_back(make_pattern(candidate));
    }
  }
  return std::make_unique<AutoPattern>(std::move(candidates));
}

}  // namespace

const NamedTable<PatternEntry>& patterns() {
  static const NamedTable<PatternEntry> table(
      "--pattern",
      {{"regular", "one point at the centre of each stratum", make_regular},
       {"random", "independent uniform points", plain<RandomPattern>},
       {"jittered", "one uniform point in each stratum", make_jittered},
       {"semi-jittered", "jitter of --jitter-extent of the stratum", make_semi_jittered},
       {"n-rooks", "one point in each row and column (Latin hypercube)", plain<NRooksPattern>},
       {"multi-jittered", "jittered and n-rooks at once", plain<MultiJitteredPattern>},
       {"poisson-disk",
        "dart throwing with a minimum distance, up to " + std::to_string(poisson_disk_max_points) +
            " points",
        make_poisson_disk},
       {"best-candidate",
        "Mitchell's best candidate, progressive, up to " +
            std::to_string(best_candidate_max_points(PatternSpec{}.best_candidate_quality)) +
            " points at the default --quality (fewer at a higher one)",
        make_best_candidate},
       {"hammersley", "i/n beside radical inverses in bases 2 and 3", constructed<make_hammersley>},
       {"halton", "radical inverses in bases 2, 3 and 5, progressive", constructed<make_halton>},
       {"larcher-pillichshammer", "i/n beside the Larcher-Pillichshammer radical inverse",
        constructed<make_larcher_pillichshammer>},
       {"sobol", "Sobol' points, Owen-scrambled, progressive", constructed<make_sobol>},
       {"auto",
        "sobol, but under --space-time motion a moving pixel takes sobol's, hammersley's or "
        "halton's points, joint or padded, whichever the moving-bar model finds the most "
        "accurate for what moves there",
        constructed<make_sobol>, make_auto_motion_shaped}});
  return table;
}

std::unique_ptr<Pattern> make_pattern(const PatternSpec& spec) {
  if (spec.dims != 2 && spec.dims != 3) {
    throw InputError("pattern dimensions must be 2 or 3, not " + std::to_string(spec.dims));
  }
  const PatternEntry& entry = patterns().at(spec.name);
  if (spec.dims == 2 && spec.space_time == SpaceTime::Padded) {
    throw InputError("--padded makes a 3D pattern: it needs --dims 3");
  }
  if (spec.dims == 2 || spec.space_time == SpaceTime::Cube) return entry.make(spec, spec.dims);
  if (spec.space_time == SpaceTime::Motion && entry.make_motion_shaped) {
    return entry.make_motion_shaped(spec);
  }
  auto padded = std::make_unique<PaddedPattern>(entry.make(spec, 2));
  if (spec.space_time == SpaceTime::Padded) return padded;
  return std::make_unique<MotionShapedPattern>(entry.make(spec, 3), std::move(padded));
}

void check_point_count(const Pattern& pattern, std::size_t n, const std::string& option) {
  const std::size_t most = pattern.traits().max_points;
  if (n <= most) return;
  throw InputError(option + " " + std::to_string(n) + ": " + pattern.name() + " designs at most " +
                   std::to_string(most) + " points per pixel in reasonable time (see --help)");
}

}  // namespace shutter
