#pragma once

#include <cstdint>

#include "filter/shutter.h"
#include "render/frame_meter.h"
#include "render/frame_scene.h"
#include "render/packet_tracer.h"
#include "render/scene_geometry.h"
#include "scene/camera.h"

namespace shutter {

// One frame as the ray-tracing integrators see it: the shutter's interval for the frame, the
// Embree scene of the motion while any line of the film is exposed, and the tracer that maps
// film samples onto both. Built at the start of each frame; the meter hears when it is done.
class TracedFrame {
 public:
  TracedFrame(const SceneGeometry& geometry, const Camera& camera, const Shutter& shutter,
              std::int64_t frame, FrameMeter& meter, Traversal traversal = Traversal::Fast)
      : exposure_(shutter.interval_of(frame, geometry.scene().frame_duration())),
        span_(shutter.span_of(frame, geometry.scene().frame_duration(), camera.readout_skew())),
        scene_(geometry, span_.open, span_.close, traversal),
        tracer_(scene_, camera, shutter, exposure_, span_, geometry.scene().frame_duration()) {
    meter.scene_built();
  }

  // When the first line of the film is exposed (all of it, for a global shutter).
  const Shutter::Interval& exposure() const { return exposure_; }
  const FrameScene& scene() const { return scene_; }
  const PacketTracer& tracer() const { return tracer_; }

 private:
  Shutter::Interval exposure_, span_;
  FrameScene scene_;
  PacketTracer tracer_;
};

}  // namespace shutter
