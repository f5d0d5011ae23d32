#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/vec3.h"

namespace shutter {

// How the hits on a part differ from one another: a checkerboard's cells in colour, a wheel's
// spokes and a fence's pickets in which one was hit (the signature the adaptive refiner
// compares). Objects supply one for each part whose hits are not all alike.
class PartHits {
 public:
  virtual ~PartHits() = default;
  // The colour lane `lane` of a traced packet sees; asked only of parts whose colour varies.
  virtual Color color(const RTCRayHit16& rays, int lane) const = 0;
  virtual std::uint32_t signature(const RTCRayHit16& rays, int lane) const = 0;
};

// How a part's surface moves: where the point of it that lies at world position `p` at time
// `from` (seconds) lies at time `to`. What the motion-vector pass follows (docs/passes.md);
// parts that never move have none.
class PartMotion {
 public:
  virtual ~PartMotion() = default;
  virtual Vec3 moved(const Vec3& p, double from, double to) const = 0;
};

// One named piece of an object with an object id of its own: a wheel's hub, rim or spokes, a
// fence's pickets, a checkerboard.
struct Part {
  std::string name;             // "wheel[0].spokes", for messages and tests
  std::uint32_t object_id = 0;  // 1-based; 0 is the background
  Color color;                  // of every hit, unless `varies`
  // Null for a part whose hits are all alike (signature 0).
  std::shared_ptr<const PartHits> hits;
  bool varies = false;  // colour comes from `hits`, not `color`
  std::shared_ptr<const PartMotion> motion;  // null for a part that never moves
};

// The name compositors pick a part's matte by: "wheel[0].spokes" becomes "wheel0/spokes",
// "checkerboard[1]" becomes "checkerboard1".
std::string matte_name(const std::string& part_name);
// Every part's matte name, indexed by object id (index 0, the background's, is empty).
std::shared_ptr<const std::vector<std::string>> matte_names(const std::vector<Part>& parts);

// Quads of two triangles each, primitive 2i and 2i+1 belonging to quad i: a hit's signature is
// the quad's index (which spoke, which picket).
class QuadIndexHits final : public PartHits {
 public:
  explicit QuadIndexHits(Color color) : color_(color) {}
  Color color(const RTCRayHit16&, int) const override { return color_; }
  std::uint32_t signature(const RTCRayHit16& rays, int lane) const override {
    return rays.hit.primID[lane] / 2;
  }

 private:
  Color color_;
};

}  // namespace shutter
