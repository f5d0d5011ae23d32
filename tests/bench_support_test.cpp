// The bench's own machinery, which no other test renders through: a method run against its
// reference on a small scene.
#include <gtest/gtest.h>

#include <cmath>

#include "app/bench_support.h"
#include "test_support.h"

namespace shutter {
namespace {

TEST(BenchSupport, AMethodRunsAgainstItsReferenceAndCountsItsSamples) {
  testing::TempDir cache;
  const RenderSettings settings{.width = 32, .height = 18, .seed = 1, .shutter = Shutter(0, 0.5)};
  const BenchScene bench =
      bench_scene(testing::wheel_scene(2.5, 32, 18), "wheel", {1, 2}, settings, cache.path().string());
  EXPECT_EQ(bench.reference_kind, "exact");
  ASSERT_EQ(bench.reference.size(), 2u);
  EmbreeDevice device;
  const SceneGeometry geometry(device, bench.scene);
  BenchMethod method;
  method.pattern = {.name = "sobol", .dims = 3};
  method.spp = 4;
  const BenchResult r = run_bench_method(method, bench, geometry);
  EXPECT_EQ(r.samples, 32u * 18 * 4 * 2);
  EXPECT_GT(r.rmse, 1e-4);
  EXPECT_LT(r.rmse, 0.2);
  // The integrator alone renders what run_bench_method measured.
  const BenchIntegrator made = make_bench_integrator(method, bench, geometry);
  const Image frame = made.integrator->render(1);
  EXPECT_TRUE(std::isfinite(frame.at(16, 9).r));
}

}  // namespace
}  // namespace shutter
