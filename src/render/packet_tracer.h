#pragma once

#include <span>

#include "filter/shutter.h"
#include "render/frame_scene.h"
#include "render/sample_value.h"
#include "scene/camera.h"

namespace shutter {

// One space-time sample on the film: a position in pixels (y down) and where in the shutter
// it looks, u in [0, 1) before the shutter's shape is applied.
struct FilmSample {
  double x = 0, y = 0;
  double u = 0;
};

// Traces film samples through one frame's scene, up to 16 at a time as one Embree packet
// (rtcIntersect16, coherent): the pattern and adaptive integrators share it, so both trace
// exactly the same rays for the same samples.
class PacketTracer {
 public:
  static constexpr std::size_t packet_size = 16;

  PacketTracer(const FrameScene& scene, const Camera& camera, const Shutter& shutter,
               double open, double close)
      : scene_(scene), camera_(camera), shutter_(shutter), open_(open), close_(close) {}

  // samples.size() <= packet_size; values receives one value per sample.
  void trace(std::span<const FilmSample> samples, std::span<SampleValue> values) const;

  // Writes the ray of film sample s into lane `lane` of a packet: what trace() sends, and
  // what the bare benchmark loop prepares in advance.
  void prepare(RTCRay16& rays, int lane, const FilmSample& s) const;

  // Any number of samples, in consecutive packets: callers order them so that neighbours in
  // the list are neighbours on the film.
  void trace_all(std::span<const FilmSample> samples, std::span<SampleValue> values) const;

 private:
  const FrameScene& scene_;
  const Camera& camera_;
  const Shutter& shutter_;
  double open_, close_;
};

}  // namespace shutter
