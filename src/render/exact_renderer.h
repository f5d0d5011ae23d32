#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/image.h"
#include "core/pass_set.h"
#include "filter/pixel_filter.h"
#include "filter/shutter.h"
#include "render/frame_integrator.h"
#include "scene/scene.h"

namespace shutter {

// The `exact` integrator, the reference of every error figure: for each pixel, the exact area
// of every flat part inside the pixel's box-filter square, integrated over the shutter and
// weighted by its shape, by adaptive Simpson quadrature to `tolerance` per moving part. An
// object's parts never overlap, so a pixel is the background plus Σ (colour − background) ·
// coverage, and each object supplies its own coverage (SceneObject::exact). Which of two
// objects is in front is not resolved: a frame where they may cover the same point at once is
// refused, naming them.
//
// A box filter of any radius; each object says which cameras it can be integrated under. Any
// other setup is refused, with the reason, and so is a frame whose estimated work
// (ExactCoverage::work) passes max_frame_work, well over ten minutes at the rates docs/exact.md
// measures.
class ExactRenderer final : public FrameIntegrator {
 public:
  static constexpr double max_frame_work = 1e10;

  // `matte_names` (render/part.h) are needed for the Cryptomatte pass, the one pass it writes.
  ExactRenderer(const Scene& scene, int width, int height, const Shutter& shutter,
                const PixelFilter& filter, double tolerance = 1e-5, PassSet passes = {},
                std::shared_ptr<const std::vector<std::string>> matte_names = nullptr);

  RenderedFrame render_frame(std::int64_t frame, FrameStats* stats = nullptr) const override;
  void check_frames(std::span<const std::int64_t> frames) const override;

  // Why the scene or options cannot be rendered exactly, and what to do instead; "" if they
  // can.
  static std::string unsupported(const Scene& scene, const PixelFilter& filter);

 private:
  struct Exposure;
  // The frame's exposure and its objects' coverages; InputError where objects may overlap.
  std::unique_ptr<const Exposure> expose(std::int64_t frame) const;
  // InputError when the frame's estimated work passes max_frame_work.
  void refuse_work(std::int64_t frame, double work) const;

  // Under a rolling shutter a pixel's box is integrated across the readout too, strip by
  // strip, from readout_strips() strips for each line of pixels along the readout.
  Color rolled_pixel(const Exposure& exposure, int px, int py, int strips) const;
  int readout_strips(const Exposure& exposure, int line) const;
  // The pixel's colour and, with `mattes`, its parts' exact shares.
  Color global_pixel(const Exposure& exposure, int px, int py, MatteRanks* mattes) const;
  // The object id of part `part` ("spokes") of the scene's object `object`.
  std::uint32_t part_id(std::size_t object, std::string_view part) const;

  const Scene& scene_;
  int width_, height_;
  Shutter shutter_;
  double radius_;  // of the box filter, in pixels
  double tolerance_;
  PassSet passes_;
  std::shared_ptr<const std::vector<std::string>> matte_names_;
  // Per object of the scene: its parts' names within it and their object ids.
  std::vector<std::vector<std::pair<std::string, std::uint32_t>>> part_ids_;
};

}  // namespace shutter
