#include "render/integrator_registry.h"

#include "core/error.h"
#include "render/corner_refiner.h"
#include "render/exact_renderer.h"
#include "render/part.h"
#include "render/progressive_refiner.h"
#include "render/taa_integrator.h"
#include "render/vector_blur_integrator.h"

namespace shutter {

namespace {

std::string supports_everything(const IntegratorSetup&) {
  return "";
}

// "" when the setup asks for no pass beyond `available`, else which it cannot write and why.
std::string passes_beyond(const IntegratorSetup& s, const PassSet& available,
                          const std::string& why) {
  const std::string missing = missing_passes(s.settings.passes, available);
  return missing.empty() ? "" : "it does not write --passes " + missing + ": " + why;
}

// The image-space integrators write only the vectors and depth they work from.
std::string image_space_passes_unsupported(const IntegratorSetup& s) {
  return passes_beyond(s, {.vectors = true, .depth = true},
                       "its passes are those of the sharp instant it starts from, and its mattes "
                       "and sample counts would describe that instant, not the image it writes");
}

}  // namespace

const NamedTable<IntegratorEntry>& refiners() {
  static const NamedTable<IntegratorEntry> table(
      "--refiner",
      {{.name = "corners",
        .help = "recursive corner-and-centre squares on a lattice",
        .uses_pattern = false,
        .unsupported = [](const IntegratorSetup& s) -> std::string {
          if (s.filter.name() == "box" && s.filter.radius() == CornerRefiner::box_radius) {
            return "";
          }
          return "--refiner corners reconstructs each pixel's own square: it needs --filter "
                 "box with radius 0.5";
        },
        .passes_unsupported =
            [](const IntegratorSetup& s) {
              return passes_beyond(s, {},
                                   "its pixels are interpolated from lattice corners that "
                                   "neighbouring pixels share, not averaged from samples of "
                                   "their own; use --refiner progressive");
            },
        .make =
            [](const IntegratorSetup& s) {
              return std::make_unique<CornerRefiner>(s.geometry, s.settings, s.adaptive);
            }},
       {.name = "progressive",
        .help = "more points of each pixel's progressive pattern where needed",
        .unsupported = supports_everything,
        .passes_unsupported = supports_everything,
        .make =
            [](const IntegratorSetup& s) {
              return std::make_unique<ProgressiveRefiner>(s.geometry, s.pattern, s.filter,
                                                          s.settings, s.adaptive);
            }}});
  return table;
}

const NamedTable<IntegratorEntry>& integrators() {
  static const NamedTable<IntegratorEntry> table(
      "--integrator",
      {{.name = "pattern",
        .help = "samples from --pattern over each pixel's filter support and the shutter",
        .unsupported = supports_everything,
        .passes_unsupported = supports_everything,
        .make =
            [](const IntegratorSetup& s) {
              return std::make_unique<FrameRenderer>(s.geometry, s.pattern, s.filter, s.settings);
            }},
       {.name = "adaptive",
        .help = "refined where samples disagree, by --refiner",
        .maps_refinement = true,
        .unsupported =
            [](const IntegratorSetup& s) {
              return refiners().at(s.adaptive.refiner).unsupported(s);
            },
        .passes_unsupported =
            [](const IntegratorSetup& s) {
              return refiners().at(s.adaptive.refiner).passes_unsupported(s);
            },
        .make = [](const IntegratorSetup& s) { return refiners().at(s.adaptive.refiner).make(s); }},
       {.name = "exact",
        .help = "analytic areas, the reference of every error figure",
        .uses_pattern = false,
        .traces_rays = false,
        .unsupported =
            [](const IntegratorSetup& s) {
              return ExactRenderer::unsupported(s.geometry.scene(), s.filter);
            },
        .passes_unsupported =
            [](const IntegratorSetup& s) {
              if (s.geometry.scene().camera.readout.rolls() && s.settings.passes.cryptomatte) {
                return std::string(
                    "it does not write --passes cryptomatte under a rolling shutter: its strips "
                    "across the readout are refined by colour, not by each part's share");
              }
              return passes_beyond(s, {.cryptomatte = true},
                                   "it takes no samples: it has no sample counts, no sampled "
                                   "motion to average into vectors and no hits to take depth "
                                   "from");
            },
        .make =
            [](const IntegratorSetup& s) {
              return std::make_unique<ExactRenderer>(
                  s.geometry.scene(), s.settings.width, s.settings.height, s.settings.shutter,
                  s.filter, s.tolerance, s.settings.passes, matte_names(s.geometry.parts()));
            }},
       {.name = "vector-blur",
        .help = "a sharp frame at mid-shutter blurred along its straight-line motion vectors",
        .unsupported =
            [](const IntegratorSetup& s) {
              return VectorBlurIntegrator::unsupported(s.geometry.scene(), s.settings.shutter);
            },
        .passes_unsupported = image_space_passes_unsupported,
        .make =
            [](const IntegratorSetup& s) {
              return std::make_unique<VectorBlurIntegrator>(s.geometry, s.pattern, s.filter,
                                                            s.settings);
            }},
       {.name = "taa",
        .help = "temporal anti-aliasing: jittered instants blended into a reprojected history",
        .uses_pattern = false,
        .unsupported =
            [](const IntegratorSetup& s) { return TaaIntegrator::unsupported(s.geometry.scene()); },
        .passes_unsupported = image_space_passes_unsupported,
        .make =
            [](const IntegratorSetup& s) {
              return std::make_unique<TaaIntegrator>(s.geometry, s.settings, s.taa_blend);
            }}});
  return table;
}

std::unique_ptr<FrameIntegrator> make_integrator(const std::string& name,
                                                 const IntegratorSetup& setup) {
  const IntegratorEntry& entry = integrators().at(name);
  if (const std::string why = entry.unsupported(setup); !why.empty()) {
    throw InputError(setup.geometry.scene().source + ": --integrator " + name +
                     " cannot render this: " + why);
  }
  if (const std::string why = entry.passes_unsupported(setup); !why.empty()) {
    throw InputError("--integrator " + name + ": " + why);
  }
  return entry.make(setup);
}

}  // namespace shutter
