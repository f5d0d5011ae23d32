#pragma once

#include <algorithm>
#include <limits>
#include <span>

#include "filter/shutter.h"
#include "render/frame_scene.h"
#include "render/sample_value.h"
#include "sampling/sample_point.h"
#include "scene/camera.h"

namespace shutter {

// One space-time sample on the film: a position in pixels (y down) and where in the shutter
// it looks, u in [0, 1) before the shutter's shape is applied.
struct FilmSample {
  // No default member values: an array of them per packet would be zeroed for every sample.
  double x, y;
  double u;
};

// A pattern coordinate in [0, 1) as an offset from the pixel centre across the filter's
// support of width `support`: where the filter weighs the sample.
inline double support_offset(double coordinate, double support) {
  return (coordinate - 0.5) * support;
}

// Where point p of pixel (px, py)'s pattern lands: x and y on the filter's support square
// around the pixel centre, t kept for the shutter. Every sampling integrator and the bare
// benchmark loop map their points by this one function, so they trace the same rays.
inline FilmSample film_sample(int px, int py, const SamplePoint& p, double support) {
  return {.x = px + 0.5 + support_offset(p.x, support),
          .y = py + 0.5 + support_offset(p.y, support),
          .u = p.t};
}

// Traces film samples through one frame's scene, up to 16 at a time as one Embree packet
// (rtcIntersect16, coherent): the pattern and adaptive integrators share it, so both trace
// exactly the same rays for the same samples.
class PacketTracer {
 public:
  static constexpr std::size_t packet_size = 16;

  // `exposure` is the first line's interval and `span` the whole frame's (seconds), the same
  // interval for a global shutter; `frame_duration` turns the readout's delays into seconds.
  PacketTracer(const FrameScene& scene, const Camera& camera, const Shutter& shutter,
               Shutter::Interval exposure, Shutter::Interval span, double frame_duration)
      : scene_(scene),
        camera_(camera),
        shutter_(shutter),
        open_(exposure.open),
        close_(exposure.close),
        span_open_(span.open),
        per_span_(span.close > span.open ? 1 / (span.close - span.open) : 0),
        span_length_(span.close - span.open),
        frame_duration_(frame_duration),
        rolling_(camera.rolling() && span.close > span.open),
        origin_(ray_origin(scene, camera)) {}

  // samples.size() <= packet_size; values receives one value per sample, and `hits`, unless
  // empty, where and when each sample that saw a surface hit it (the sky's are left as they are).
  void trace(std::span<const FilmSample> samples, std::span<SampleValue> values,
             std::span<SampleHit> hits = {}) const;

  // Writes the ray of film sample s into lane `lane` of a packet: what trace() sends, and
  // what the bare benchmark loop prepares in advance. Inline: it runs once per sample.
  void prepare(RTCRay16& rays, int lane, const FilmSample& s) const {
    write_ray(rays, lane, s.x, s.y, time_of(s.x, s.y, warp(s.u)));
  }

  // All sixteen lanes at once, in loops: the shutter's warp (a call for shaped shutters), the
  // times, then the camera's arithmetic; the last two, without a branch inside, vectorise.
  void prepare_packet(std::span<const FilmSample, packet_size> samples, RTCRay16& rays) const {
    double warped[packet_size];
    for (std::size_t lane = 0; lane < packet_size; ++lane) warped[lane] = warp(samples[lane].u);
    RayTime times[packet_size];
    if (rolling_) {
      for (std::size_t lane = 0; lane < packet_size; ++lane) {
        times[lane] = rolled_time(samples[lane].x, samples[lane].y, warped[lane]);
      }
    } else {
      for (std::size_t lane = 0; lane < packet_size; ++lane) times[lane] = global_time(warped[lane]);
    }
    for (std::size_t lane = 0; lane < packet_size; ++lane) {
      write_ray(rays, static_cast<int>(lane), samples[lane].x, samples[lane].y, times[lane]);
    }
  }

  // Intersects a packet whose `valid` lanes (-1; the others 0) were prepared: for callers
  // that read the hits themselves, as the pattern integrator reads only colours.
  void intersect(const int* valid, RTCRayHit16& rays) const;

  // Where the ray of lane `lane` of an intersected packet hit (world space), and when
  // (seconds): what the motion-vector pass follows from.
  // In float from the origin, as Embree found it: no finer than its hit distance anyway.
  Vec3 hit_point(const RTCRayHit16& rays, int lane) const {
    const float t = rays.ray.tfar[lane];
    return {origin_.x + (rays.ray.org_x[lane] + t * rays.ray.dir_x[lane]),
            origin_.y + (rays.ray.org_y[lane] + t * rays.ray.dir_y[lane]),
            origin_.z + (rays.ray.org_z[lane] + t * rays.ray.dir_z[lane])};
  }
  double seen_at(const RTCRayHit16& rays, int lane) const {
    return span_open_ + rays.ray.time[lane] * span_length_;
  }

  // Any number of samples, in consecutive packets: callers order them so that neighbours in
  // the list are neighbours on the film.
  void trace_all(std::span<const FilmSample> samples, std::span<SampleValue> values,
                 std::span<SampleHit> hits = {}) const;

 private:
  // Where in the open interval a sample looks, after the shutter's shape: both the camera
  // (absolute time) and Embree's motion blur (time in [0, 1]) use it.
  double warp(double u) const { return shutter_.instantaneous() ? 0.0 : shutter_.warp(u); }

  // Where Embree's space has its zero (SceneGeometry::origin), less how far orthographic rays
  // must move back along z to start above everything in the frame (Embree traces forward from
  // the ray origin only): nothing where they already do, and never for the pinhole.
  static Vec3 ray_origin(const FrameScene& scene, const Camera& camera) {
    Vec3 origin = scene.geometry().origin();
    if (camera.orthographic()) {
      origin.z -= std::max(0.0, scene.top_z() + 1 - (Camera::orthographic_start_z - origin.z));
    }
    return origin;
  }

  // A sample's time: absolute (seconds), for the camera, and in [0, 1] across the frame's
  // span, for Embree's motion blur.
  struct RayTime {
    double seconds, motion;
  };
  // A global shutter's time is its warped place in the open interval, in Embree's time too.
  RayTime global_time(double warped) const { return {open_ + warped * (close_ - open_), warped}; }
  // Under a rolling shutter the sample's line opens later by its readout delay.
  RayTime rolled_time(double x, double y, double warped) const {
    const double seconds =
        open_ + camera_.readout_delay(x, y) * frame_duration_ + warped * (close_ - open_);
    return {seconds, std::clamp((seconds - span_open_) * per_span_, 0.0, 1.0)};
  }
  RayTime time_of(double x, double y, double warped) const {
    return rolling_ ? rolled_time(x, y, warped) : global_time(warped);
  }

  void write_ray(RTCRay16& rays, int lane, double x, double y, RayTime time) const {
    const Ray ray = camera_.ray(x, y, time.seconds);
    rays.org_x[lane] = static_cast<float>(ray.origin.x - origin_.x);
    rays.org_y[lane] = static_cast<float>(ray.origin.y - origin_.y);
    rays.org_z[lane] = static_cast<float>(ray.origin.z - origin_.z);
    rays.dir_x[lane] = static_cast<float>(ray.direction.x);
    rays.dir_y[lane] = static_cast<float>(ray.direction.y);
    rays.dir_z[lane] = static_cast<float>(ray.direction.z);
    rays.tnear[lane] = 0.0f;
    rays.tfar[lane] = std::numeric_limits<float>::infinity();
    rays.time[lane] = static_cast<float>(time.motion);
    rays.mask[lane] = ~0u;
    rays.flags[lane] = 0;
    rays.id[lane] = static_cast<unsigned>(lane);
  }

  const FrameScene& scene_;
  const Camera& camera_;
  const Shutter& shutter_;
  double open_, close_;          // the first line's exposure, seconds
  double span_open_, per_span_;  // the frame's span: its start and 1 / its length
  double span_length_;
  double frame_duration_;
  bool rolling_;
  Vec3 origin_;
};

}  // namespace shutter
