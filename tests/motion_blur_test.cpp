#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "objects/wheel.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"
#include "test_support.h"

namespace shutter {
namespace {

// Fraction of the circle of radius rho that the spokes cover: each spoke spans the angles
// where its rectangle's half-width reaches, ±asin(w / 2ρ).
double spoke_coverage(const Wheel& w, double rho) {
  return w.spokes * 2.0 * std::asin(0.5 * w.spoke_width / rho) / (2.0 * std::numbers::pi);
}

Image render(const Scene& scene, double shutter_angle, int spp, std::int64_t frame = 0,
             const std::string& pattern_name = "jittered") {
  EmbreeDevice device;
  SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = pattern_name, .dims = 3});
  BoxFilter filter;
  RenderSettings settings{.width = scene.camera.width,
                          .height = scene.camera.height,
                          .samples_per_pixel = spp,
                          .seed = 11,
                          .shutter = Shutter::from_angle(shutter_angle)};
  return FrameRenderer(geometry, *pattern, filter, settings).render(frame);
}

// At F/k revolutions per second the wheel turns exactly one spoke spacing while a 360° shutter
// is open, so every point of the spoke annulus is covered for the fraction of the time that the
// spokes cover its circle. The pixel's value is that fraction averaged over the pixel square.
// The spokes sweep ~7.5 pixel widths per exposure, so even jittered samples converge slowly:
// at 16384 spp single renders miss by up to 1.6e-3, and the mean of 8 seeds is within 6.5e-4
// of the reference (no bias), so the bound is 3e-3.
TEST(MotionBlur, OpenShutterConvergesToTheTimeAveragedCoverage) {
  const Scene scene = testing::wheel_scene(24.0 / 8, 64, 36);
  const Wheel& w = scene.object<Wheel>(0);
  const Image image = render(scene, 360, 16384);

  const double pixel = 2.4 / 36, left = -0.5 * 64 * pixel, top = 1.2;
  for (auto [px, py] : {std::pair{39, 17}, std::pair{24, 12}, std::pair{36, 9}}) {
    double expected = 0;
    const int n = 200;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        const double x = left + (px + (a + 0.5) / n) * pixel;
        const double y = top - (py + (b + 0.5) / n) * pixel;
        const double rho = std::hypot(x, y);
        ASSERT_GT(rho, w.hub_radius);
        ASSERT_LT(rho, w.spoke_outer_x() - w.spoke_width);
        expected += spoke_coverage(w, rho);
      }
    }
    expected /= n * n;
    EXPECT_NEAR(image.at(px, py).r, expected, 3e-3) << "pixel " << px << "," << py;
  }
}

// The shutter is normalised: the wheel's total painted area never changes as it turns, so the
// mean of a frame is the same with the shutter shut to an instant or open all the way.
TEST(MotionBlur, ALongerShutterBlursButDoesNotBrighten) {
  const Scene scene = testing::wheel_scene(1.3, 96, 54);
  auto mean = [](const Image& image) {
    double sum = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) sum += image.at(x, y).r;
    }
    return sum / (image.width() * image.height());
  };
  const double instant = mean(render(scene, 0, 64, 3));
  const double open = mean(render(scene, 360, 64, 3));
  EXPECT_NEAR(open, instant, 2e-3);
  EXPECT_GT(instant, 0.05);
}

// With the shutter at an instant, a pixel inside a spoke is the spoke's colour exactly: no
// sample sees anything else.
TEST(MotionBlur, InstantaneousShutterDoesNotBlur) {
  const Scene scene = testing::wheel_scene(3.0, 64, 37);
  const Image image = render(scene, 0, 16);
  // Pixel (44, 18) lies inside the spoke along +x at t = 0 (the middle row spans y = ±0.032,
  // the spoke ±0.04); pixel (44, 14) lies between that spoke and the next.
  EXPECT_EQ(image.at(44, 18).r, 1.0f);
  EXPECT_EQ(image.at(44, 14).r, 0.0f);
}

}  // namespace
}  // namespace shutter
