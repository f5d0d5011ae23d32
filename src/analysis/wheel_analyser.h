#pragma once

#include <optional>

#include "core/image.h"

namespace shutter {

// Where to look for a wheel's spokes in a frame, in pixels (y down): rings between two radii
// around the centre, avoiding hub and rim.
struct WheelRing {
  double center_x = 0, center_y = 0;
  double inner_radius = 0, outer_radius = 0;
  int spokes = 8;
};

struct SpokeMeasurement {
  double phase = 0;     // the spoke pattern's angle, radians counter-clockwise, mod 2π/k
  double contrast = 0;  // |c_k| / c_0 · 2: the modulation depth of the k-th harmonic
  // The same depth at the harmonics beside k that no spoke pattern has (k ± 1, 2, 3, not
  // multiples of k), RMS: what noise and blur alone give. Below a few times it, the phase
  // is noise and no apparent speed can be read.
  double noise_contrast = 0;
  bool readable() const { return contrast > readable_factor * noise_contrast; }
  static constexpr double readable_factor = 3;
};

// The k-th angular harmonic c_k = Σ I(φ) e^{−ikφ} of luminance sampled on the rings (bilinear,
// 1024 angles on each of 8 radii), and c_0 = Σ I; the noise harmonics likewise.
SpokeMeasurement measure_spokes(const Image& frame, const WheelRing& ring);

// Frame after frame, the apparent rotation: the step of the pattern's phase wrapped to
// (−π/k, π/k], which is all a sampled sequence can tell about it.
struct WheelMotion {
  SpokeMeasurement spokes;
  std::optional<double> apparent_speed;  // revolutions per second; none for the first frame
};

class WheelTracker {
 public:
  WheelTracker(const WheelRing& ring, double fps) : ring_(ring), fps_(fps) {}
  WheelMotion add(const Image& frame);

 private:
  WheelRing ring_;
  double fps_;
  std::optional<double> previous_phase_;
};

double contrast_db(double contrast);

struct Scene;
struct Wheel;
// Wheel `index` of a scene, for an analyser to find on the film: one the scene has, seen by
// an orthographic camera. InputError naming the scene otherwise.
const Wheel& analysed_wheel(const Scene& scene, std::size_t index);
// The ring for wheel `index` of an orthographic scene rendered at width × height: between 1.3
// hub radii and 0.9 of the spokes' length, clear of hub and rim. Throws InputError otherwise.
WheelRing ring_for_wheel(const Scene& scene, std::size_t index, int width, int height);

}  // namespace shutter
