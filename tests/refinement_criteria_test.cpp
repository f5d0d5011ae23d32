#include "render/refinement_criteria.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace shutter {
namespace {

// samples_differ is the criteria on a pair written out for the refinement in time's hot loop:
// it must answer as SampleSummary does for the same two samples, under every set of criteria,
// on pairs near each threshold as well as far from it.
TEST(RefinementCriteria, TwoSamplesDifferExactlyWhenTheirSummaryNeedsRefinement) {
  std::uint64_t state = 3;
  const auto next = [&] {
    state = state * 6364136223846793005u + 1442695040888963407u;
    return static_cast<std::uint32_t>(state >> 33);
  };
  const auto unit = [&] { return static_cast<float>(next() % 1024) / 1023.0f; };
  int differing = 0, agreeing = 0;
  for (int flags = 0; flags < 32; ++flags) {
    RefinementCriteria c;
    c.contrast = flags & 1;
    c.variance = flags & 2;
    c.object = flags & 4;
    c.signature = flags & 8;
    c.trace_hash = flags & 16;
    for (int trial = 0; trial < 2000; ++trial) {
      SampleValue a{.color = {unit(), unit(), unit()}, .object = next() % 3,
                    .signature = next() % 3, .trace_hash = next() % 3};
      SampleValue b = a;
      // Half the pairs a small step apart, near the thresholds; the rest anywhere.
      if (trial % 2 == 0) {
        b.color = {a.color.r + 0.05f * unit(), a.color.g + 0.05f * unit(), a.color.b};
      } else {
        b = {.color = {unit(), unit(), unit()}, .object = next() % 3, .signature = next() % 3,
             .trace_hash = next() % 3};
      }
      const std::array<SampleValue, 2> pair{a, b};
      const bool expected = needs_refinement(c, pair);
      ASSERT_EQ(samples_differ(c, a, b), expected) << "criteria " << flags << ", trial " << trial;
      (expected ? differing : agreeing) += 1;
    }
  }
  // Both answers occur, so the comparison says something.
  EXPECT_GT(differing, 1000);
  EXPECT_GT(agreeing, 1000);
}

}  // namespace
}  // namespace shutter
