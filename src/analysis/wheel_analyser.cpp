#include "analysis/wheel_analyser.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "core/bilinear.h"
#include "core/error.h"
#include "core/luminance.h"
#include "objects/wheel.h"
#include "scene/camera.h"

namespace shutter {

namespace {

constexpr int angles = 1024;
constexpr int radii = 8;

// Bilinear luminance at film position (x, y), in double, as the harmonics sum it.
double sample(const Image& image, double x, double y) {
  const BilinearTaps t = bilinear_taps(image.width(), image.height(), x, y);
  const double ax = t.ax, ay = t.ay;
  return (1 - ay) *
             ((1 - ax) * luminance(image.at(t.x0, t.y0)) + ax * luminance(image.at(t.x1, t.y0))) +
         ay * ((1 - ax) * luminance(image.at(t.x0, t.y1)) + ax * luminance(image.at(t.x1, t.y1)));
}

}  // namespace

namespace {

// The harmonics beside k that a k-spoke pattern does not have.
std::vector<int> noise_harmonics(int k) {
  std::vector<int> orders;
  for (int d = -3; d <= 3; ++d) {
    if (d != 0 && k + d > 0 && (k + d) % k != 0) orders.push_back(k + d);
  }
  return orders;
}

}  // namespace

SpokeMeasurement measure_spokes(const Image& frame, const WheelRing& ring) {
  std::complex<double> harmonic = 0;
  const std::vector<int> noise_orders = noise_harmonics(ring.spokes);
  std::vector<std::complex<double>> noise(noise_orders.size());
  double mean = 0;
  for (int r = 0; r < radii; ++r) {
    const double radius =
        ring.inner_radius + (ring.outer_radius - ring.inner_radius) * (r + 0.5) / radii;
    for (int a = 0; a < angles; ++a) {
      const double phi = 2 * std::numbers::pi * a / angles;
      // Counter-clockwise on screen: y grows downwards.
      const double value = sample(frame, ring.center_x + radius * std::cos(phi),
                                  ring.center_y - radius * std::sin(phi));
      harmonic += value * std::polar(1.0, -ring.spokes * phi);
      for (std::size_t i = 0; i < noise.size(); ++i) {
        noise[i] += value * std::polar(1.0, -noise_orders[i] * phi);
      }
      mean += value;
    }
  }
  SpokeMeasurement m;
  // For I = a(1 + m cos k(φ − θ)), c_k = a·m·N/2 e^{−ikθ} and c_0 = a·N.
  m.phase = -std::arg(harmonic) / ring.spokes;
  m.contrast = mean > 0 ? 2 * std::abs(harmonic) / mean : 0;
  double squares = 0;
  for (const auto& c : noise) squares += std::norm(c);
  m.noise_contrast = mean > 0 && !noise.empty() ? 2 * std::sqrt(squares / noise.size()) / mean : 0;
  return m;
}

WheelMotion WheelTracker::add(const Image& frame) {
  WheelMotion motion{measure_spokes(frame, ring_), std::nullopt};
  if (previous_phase_) {
    const double period = 2 * std::numbers::pi / ring_.spokes;
    double step = std::remainder(motion.spokes.phase - *previous_phase_, period);
    if (step <= -0.5 * period) step += period;  // the interval (−π/k, π/k]
    motion.apparent_speed = step * fps_ / (2 * std::numbers::pi);
  }
  previous_phase_ = motion.spokes.phase;
  return motion;
}

double contrast_db(double contrast) {
  return 20 * std::log10(std::max(contrast, 1e-12));
}

const Wheel& analysed_wheel(const Scene& scene, std::size_t index) {
  const auto wheels = scene.all<Wheel>();
  if (index >= wheels.size()) {
    throw InputError(scene.source + ": has no wheel[" + std::to_string(index) + "]");
  }
  if (!std::holds_alternative<OrthographicProjection>(scene.camera.projection)) {
    throw InputError(scene.source + ": finding a wheel needs an orthographic camera");
  }
  return *wheels[index];
}

WheelRing ring_for_wheel(const Scene& scene, std::size_t index, int width, int height) {
  const Wheel& w = analysed_wheel(scene, index);
  const Camera camera(scene.camera, width, height);
  const Point2 centre = camera.project({w.center_x, w.center_y, 0}, 0);
  const double scale = camera.pixels_per_unit();
  return {.center_x = centre.x,
          .center_y = centre.y,
          .inner_radius = 1.3 * w.hub_radius * scale,
          .outer_radius = 0.9 * w.spoke_outer_x() * scale,
          .spokes = w.spokes};
}

}  // namespace shutter
