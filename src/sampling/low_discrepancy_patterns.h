#pragma once

#include <functional>
#include <memory>

#include "sampling/pattern.h"
#include "sampling/precomputed_sets.h"
#include "sampling/randomization.h"

namespace shutter {

// The lecture's deterministic constructions. Their raw n-point set is the same in every pixel,
// so it is built once per n and only randomised per pixel: by a toroidal (Cranley–Patterson)
// shift, or, for Sobol', by Owen scrambling, which keeps the net structure a shift breaks.
// Owen scrambling costs four multiplications per coordinate, more than tracing allows per
// sample, so a pool of 16 scramblings is built once per n and each pixel takes one of them
// at random and XORs each coordinate with a random 32-bit digital shift. The shift keeps every
// net property, a scrambling followed by a shift is again an Owen scrambling, and a pixel's
// estimate is unbiased given the scrambling it took, so two pixels' errors are uncorrelated
// even when they share one.
//   hammersley              (i/N, g₂(i)), 3D (i/N, g₂(i), g₃(i)); needs N up front
//   halton                  (g₂(i), g₃(i)), 3D adds g₅(i); progressive
//   larcher-pillichshammer  (i/N, LP₂(i)), 3D adds g₃(i); LP₂ is g₂ with XOR for addition
//   sobol                   the first three Sobol' dimensions (Joe–Kuo); progressive
class ConstructedPattern final : public BasicPattern {
 public:
  // Writes the raw first out.size() points of the construction.
  using Construction = std::function<void(std::span<SamplePoint>)>;
  ConstructedPattern(std::string name, int dims, PatternTraits traits, Construction construction,
                     Randomization randomization);

  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  // A point as 32-bit fractions: the form scrambled sets are kept in, so that a pixel's
  // digital shift is one XOR per coordinate.
  struct PointBits {
    std::uint32_t x, y, t;
  };

  Randomization randomization_;
  PrecomputedSets<SamplePoint> raw_;
  PrecomputedSets<PointBits> scrambled_;  // built only when Owen-scrambling
};

// Each randomised its own way (a toroidal shift; Sobol', Owen scrambling) unless `randomized`
// is false, which gives the raw construction.
std::unique_ptr<Pattern> make_hammersley(int dims, bool randomized);
std::unique_ptr<Pattern> make_halton(int dims, bool randomized);
std::unique_ptr<Pattern> make_larcher_pillichshammer(int dims, bool randomized);
std::unique_ptr<Pattern> make_sobol(int dims, bool randomized);

// The raw (unscrambled) Sobol' bits of index i in dimension 0, 1 or 2.
std::uint32_t sobol_bits(std::uint32_t i, int dimension);

}  // namespace shutter
