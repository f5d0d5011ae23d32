#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "sampling/pixel_motion.h"
#include "sampling/sample_point.h"

namespace shutter {

// The most points a pixel may ask any pattern for: --spp and --n.
inline constexpr std::size_t max_pattern_points = std::size_t{1} << 20;

// What a pattern can do, so the renderer and the refiner can decide without knowing which
// pattern runs.
struct PatternTraits {
  bool progressive = false;  // every prefix of a set is itself a well-spread set
  bool needs_count = false;  // the set depends on n (asking for more points changes all of them)
  bool can_fail = false;     // may place fewer points than asked for
  bool shapes_to_motion = false;  // generate_shaped_pixels() shapes its strata to the motion
  // It picks each pixel's points by the pixel's motion (--space-time motion), which the
  // renderer then computes and passes to generate_moving_pixels().
  bool follows_motion = false;
  // The most points it designs a set of in a few seconds; asking for more is an input error
  // (pattern_factory.h check_point_count) rather than a wait of minutes.
  std::size_t max_points = max_pattern_points;
};

// A sampling pattern: n points in [0,1)^dims for one pixel of one frame, from that pixel's key
// (core/hash.h pixel_key). Implementations are immutable and safe to share across threads:
// what they cache is built once per n under a lock (PrecomputedSets), and their working
// memory is per-thread scratch inside generate(), never state a caller can observe.
class Pattern {
 public:
  virtual ~Pattern() = default;

  virtual std::string name() const = 0;
  virtual int dimensions() const = 0;  // 2 or 3
  virtual PatternTraits traits() const = 0;

  // Fills `out` with out.size() points and returns how many were placed: out.size() except
  // for patterns that can fail, which leave the rest of `out` untouched.
  virtual std::size_t generate(std::uint64_t key, std::span<SamplePoint> out) const = 0;

  // The points of several pixels, exactly as generate() gives them: pixel p's n =
  // out.size() / keys.size() points go to out[p·n, (p+1)·n) and their count to placed[p]. The
  // renderer asks for a packet's pixels at once, so that the cheapest patterns pay their
  // per-call costs (the set lookup, the strata) once per packet rather than once per pixel.
  virtual void generate_pixels(std::span<const std::uint64_t> keys, std::span<SamplePoint> out,
                               std::span<std::size_t> placed) const {
    if (keys.empty()) return;
    const std::size_t n = out.size() / keys.size();
    for (std::size_t p = 0; p < keys.size(); ++p) {
      placed[p] = generate(keys[p], out.subspan(p * n, n));
    }
  }

  // The points of pixels whose content all moves as `motion` says (sampling/space_time.h), out
  // as generate_pixels() lays them out, from a pattern that shapes its strata to it
  // (PatternTraits::shapes_to_motion); the others give generate_pixels()'s points.
  virtual void generate_shaped_pixels(std::span<const std::uint64_t> keys,
                                      const PixelMotion& /*motion*/, std::span<SamplePoint> out,
                                      std::span<std::size_t> placed) const {
    generate_pixels(keys, out, placed);
  }

  // generate_pixels() for pixels whose content all moves as `motion` says (the renderer asks
  // per packet, whose motion is the block's): what it asks of a pattern made with --space-time
  // motion (sampling/motion_shaped_pattern.h). Other patterns spread their points the one way
  // they were made to.
  virtual void generate_moving_pixels(std::span<const std::uint64_t> keys,
                                      const PixelMotion& /*motion*/, std::span<SamplePoint> out,
                                      std::span<std::size_t> placed) const {
    generate_pixels(keys, out, placed);
  }
};

// The common case: a pattern whose name, dimension count and traits are fixed when it is made.
class BasicPattern : public Pattern {
 public:
  BasicPattern(std::string name, int dims, PatternTraits traits)
      : name_(std::move(name)), dims_(dims), traits_(traits) {}

  std::string name() const override { return name_; }
  int dimensions() const override { return dims_; }
  PatternTraits traits() const override { return traits_; }

 protected:
  std::string name_;
  int dims_;
  PatternTraits traits_;
};

}  // namespace shutter
