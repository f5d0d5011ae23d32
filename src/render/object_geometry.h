#pragma once

#include <string>

namespace shutter {

class FrameScene;

// An object's Embree geometry in one render, as its build() left it: each frame, it adds the
// object's moving instances for that frame's shutter interval [open, close] (seconds). Objects
// that do not move build only static meshes and return no ObjectGeometry.
class ObjectGeometry {
 public:
  virtual ~ObjectGeometry() = default;
  // Why the motion in [open, close] is more than Embree can be given, or "" when it is not.
  virtual std::string motion_unsupported(double /*open*/, double /*close*/) const { return ""; }
  // Only called when motion_unsupported() is "".
  virtual void add_motion(FrameScene& frame, double open, double close) const = 0;
};

}  // namespace shutter
