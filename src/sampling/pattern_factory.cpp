#include "sampling/pattern_factory.h"

#include "core/error.h"
#include "core/name_list.h"
#include "sampling/designed_patterns.h"
#include "sampling/low_discrepancy_patterns.h"
#include "sampling/multi_jittered_pattern.h"
#include "sampling/n_rooks_pattern.h"
#include "sampling/padded_pattern.h"
#include "sampling/random_pattern.h"
#include "sampling/stratified_pattern.h"

namespace shutter {

const std::vector<std::string>& pattern_names() {
  static const std::vector<std::string> names = {"regular",
                                                 "random",
                                                 "jittered",
                                                 "semi-jittered",
                                                 "n-rooks",
                                                 "multi-jittered",
                                                 "poisson-disk",
                                                 "best-candidate",
                                                 "hammersley",
                                                 "halton",
                                                 "larcher-pillichshammer",
                                                 "sobol"};
  return names;
}

namespace {

std::unique_ptr<Pattern> make_base(const PatternSpec& spec, int dims) {
  const Randomization r = spec.randomized ? Randomization::ToroidalShift : Randomization::None;
  const std::string& n = spec.name;
  if (n == "regular") return std::make_unique<StratifiedPattern>(n, dims, 0.0);
  if (n == "random") return std::make_unique<RandomPattern>(dims);
  if (n == "jittered") return std::make_unique<StratifiedPattern>(n, dims, 1.0);
  if (n == "semi-jittered") {
    if (!(spec.jitter_extent > 0 && spec.jitter_extent < 1)) {
      throw InputError("semi-jittered: the jitter extent must be between 0 and 1 (exclusive)");
    }
    return std::make_unique<StratifiedPattern>(n, dims, spec.jitter_extent);
  }
  if (n == "n-rooks") return std::make_unique<NRooksPattern>(dims);
  if (n == "multi-jittered") return std::make_unique<MultiJitteredPattern>(dims);
  if (n == "poisson-disk") {
    if (!(spec.poisson_radius > 0 && spec.poisson_radius <= 1)) {
      throw InputError("poisson-disk: the relative radius must be in (0, 1]");
    }
    if (!(spec.poisson_time_scale > 0 && spec.poisson_time_scale <= 100)) {
      throw InputError("poisson-disk: the time scale must be in (0, 100]");
    }
    return std::make_unique<PoissonDiskPattern>(dims, spec.poisson_radius, spec.poisson_time_scale,
                                                r);
  }
  if (n == "best-candidate") {
    if (spec.best_candidate_quality < 1 || spec.best_candidate_quality > 1000) {
      throw InputError("best-candidate: the quality factor must be from 1 to 1000");
    }
    return std::make_unique<BestCandidatePattern>(dims, spec.best_candidate_quality, r);
  }
  if (n == "hammersley") return make_hammersley(dims, r);
  if (n == "halton") return make_halton(dims, r);
  if (n == "larcher-pillichshammer") return make_larcher_pillichshammer(dims, r);
  if (n == "sobol") return make_sobol(dims, r);
  throw InputError("unknown pattern '" + n + "' (choose one of: " + join(pattern_names()) + ")");
}

}  // namespace

std::unique_ptr<Pattern> make_pattern(const PatternSpec& spec) {
  if (spec.dims != 2 && spec.dims != 3) {
    throw InputError("pattern dimensions must be 2 or 3, not " + std::to_string(spec.dims));
  }
  if (spec.padded) {
    if (spec.dims != 3) throw InputError("--padded makes a 3D pattern: it needs --dims 3");
    return std::make_unique<PaddedPattern>(make_base(spec, 2));
  }
  return make_base(spec, spec.dims);
}

}  // namespace shutter
