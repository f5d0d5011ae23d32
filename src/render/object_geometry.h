#pragma once

namespace shutter {

class FrameScene;

// An object's Embree geometry in one render, as its build() left it: each frame, it adds the
// object's moving instances for that frame's shutter interval [open, close] (seconds). Objects
// that do not move build only static meshes and return no ObjectGeometry.
class ObjectGeometry {
 public:
  virtual ~ObjectGeometry() = default;
  virtual void add_motion(FrameScene& frame, double open, double close) const = 0;
};

}  // namespace shutter
