#include "analysis/convergence.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "sampling/pattern_factory.h"

namespace shutter {
namespace {

double slope_of(const PatternSpec& spec, bool moving) {
  const auto pattern = make_pattern(spec);
  return convergence_curve(*pattern, moving ? TestIntegrand::MovingDisk : TestIntegrand::StaticDisk,
                           16, 4096, 512)
      .slope;
}

struct Expectation {
  PatternSpec spec;
  bool moving;
  double slope;
};

class Convergence : public ::testing::TestWithParam<Expectation> {};

TEST_P(Convergence, MeanSquaredErrorFallsAtTheKnownRate) {
  const Expectation& e = GetParam();
  const double slope = slope_of(e.spec, e.moving);
  RecordProperty("slope", std::to_string(slope));
  std::printf("%s%s %dD %s: slope %.3f\n", e.spec.name.c_str(),
              e.spec.space_time == SpaceTime::Padded ? "+padded" : "", e.spec.dims,
              e.moving ? "moving" : "static", slope);
  EXPECT_NEAR(slope, e.slope, 0.15);
}

std::string expectation_name(const ::testing::TestParamInfo<Expectation>& info) {
  std::string s =
      info.param.spec.name + (info.param.spec.space_time == SpaceTime::Padded ? "_padded" : "") +
      "_" + std::to_string(info.param.spec.dims) + "d_" + (info.param.moving ? "moving" : "static");
  for (char& c : s) c = c == '-' ? '_' : c;
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Slopes, Convergence,
    ::testing::Values(
        Expectation{{.name = "random", .dims = 3}, true, -1.0},
        Expectation{{.name = "n-rooks", .dims = 3}, true, -1.0},
        Expectation{{.name = "jittered", .dims = 3}, true, -4.0 / 3},
        Expectation{{.name = "halton", .dims = 3}, true, -4.0 / 3},
        Expectation{{.name = "sobol", .dims = 3}, true, -4.0 / 3},
        Expectation{{.name = "jittered", .dims = 3, .space_time = SpaceTime::Padded}, true, -1.0},
        Expectation{{.name = "jittered", .dims = 2}, false, -1.5}),
    expectation_name);

}  // namespace
}  // namespace shutter
