#pragma once

#include "sampling/pattern.h"
#include "sampling/randomization.h"

namespace shutter {

// The lecture's deterministic constructions, each decorrelated between pixels by a toroidal
// (Cranley–Patterson) shift unless asked for the raw set.

// Hammersley: (i/N, g₂(i)) and in 3D (i/N, g₂(i), g₃(i)). Excellent discrepancy, but the set
// depends on N, so it cannot be refined by adding points.
class HammersleyPattern final : public Pattern {
 public:
  HammersleyPattern(int dims, Randomization r) : dims_(dims), randomization_(r) {}
  std::string name() const override { return "hammersley"; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return {.needs_count = true}; }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  int dims_;
  Randomization randomization_;
};

// Halton: (g₂(n), g₃(n)) and in 3D (g₂, g₃, g₅). A sequence: every prefix is well spread.
class HaltonPattern final : public Pattern {
 public:
  HaltonPattern(int dims, Randomization r) : dims_(dims), randomization_(r) {}
  std::string name() const override { return "halton"; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return {.progressive = true}; }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  int dims_;
  Randomization randomization_;
};

// Larcher–Pillichshammer: (i/N, LP₂(i)), the XOR variant of g₂, and in 3D (i/N, LP₂(i), g₃(i)).
// For N = 2^m its 2D set is a (0, m, 2)-net with lower discrepancy than Hammersley's.
class LarcherPillichshammerPattern final : public Pattern {
 public:
  LarcherPillichshammerPattern(int dims, Randomization r) : dims_(dims), randomization_(r) {}
  std::string name() const override { return "larcher-pillichshammer"; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return {.needs_count = true}; }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  int dims_;
  Randomization randomization_;
};

// Sobol' (the first three dimensions, Joe–Kuo direction numbers), Owen-scrambled per pixel
// with Laine–Karras style hashing (Burley 2020): the baseline of production renderers. Owen
// scrambling keeps the net structure that a toroidal shift would break.
class SobolPattern final : public Pattern {
 public:
  SobolPattern(int dims, Randomization r) : dims_(dims), randomization_(r) {}
  std::string name() const override { return "sobol"; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return {.progressive = true}; }
  std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const override;

 private:
  int dims_;
  Randomization randomization_;
};

// The raw (unscrambled) Sobol' bits of index i in dimension 0, 1 or 2.
std::uint32_t sobol_bits(std::uint32_t i, int dimension);

}  // namespace shutter
