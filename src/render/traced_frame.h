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
// Embree scene of the motion in that interval, and the tracer that maps film samples onto
// both. Built at the start of each frame; the meter hears when it is done.
class TracedFrame {
 public:
  TracedFrame(const SceneGeometry& geometry, const Camera& camera, const Shutter& shutter,
              std::int64_t frame, FrameMeter& meter)
      : interval_(shutter.interval_of(frame, geometry.scene().frame_duration())),
        scene_(geometry, interval_.open, interval_.close),
        tracer_(scene_, camera, shutter, interval_.open, interval_.close) {
    meter.scene_built();
  }

  const Shutter::Interval& interval() const { return interval_; }
  const FrameScene& scene() const { return scene_; }
  const PacketTracer& tracer() const { return tracer_; }

 private:
  Shutter::Interval interval_;
  FrameScene scene_;
  PacketTracer tracer_;
};

}  // namespace shutter
