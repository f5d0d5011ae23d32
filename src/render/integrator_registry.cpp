#include "render/integrator_registry.h"

#include "core/error.h"
#include "render/corner_refiner.h"
#include "render/exact_renderer.h"
#include "render/progressive_refiner.h"

namespace shutter {

namespace {

std::string supports_everything(const IntegratorSetup&) {
  return "";
}

}  // namespace

const NamedTable<IntegratorEntry>& refiners() {
  static const NamedTable<IntegratorEntry> table(
      "--refiner",
      {{.name = "corners",
        .help = "recursive corner-and-centre squares on a lattice",
        .uses_pattern = false,
        .unsupported = [](const IntegratorSetup& s) -> std::string {
          if (s.filter.name() == "box" && s.filter.radius() == 0.5) return "";
          return "--refiner corners reconstructs each pixel's own square: it needs --filter "
                 "box with radius 0.5";
        },
        .make =
            [](const IntegratorSetup& s) {
              return std::make_unique<CornerRefiner>(s.geometry, s.settings, s.adaptive);
            }},
       {.name = "progressive",
        .help = "more points of each pixel's progressive pattern where needed",
        .unsupported = supports_everything,
        .make = [](const IntegratorSetup& s) {
          return std::make_unique<ProgressiveRefiner>(s.geometry, s.pattern, s.filter, s.settings,
                                                      s.adaptive);
        }}});
  return table;
}

const NamedTable<IntegratorEntry>& integrators() {
  static const NamedTable<IntegratorEntry> table(
      "--integrator",
      {{.name = "pattern",
        .help = "samples from --pattern over each pixel's filter support and the shutter",
        .unsupported = supports_everything,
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
        .make = [](const IntegratorSetup& s) { return refiners().at(s.adaptive.refiner).make(s); }},
       {.name = "exact",
        .help = "analytic areas, the reference of every error figure",
        .uses_pattern = false,
        .traces_rays = false,
        .unsupported =
            [](const IntegratorSetup& s) {
              return ExactRenderer::unsupported(s.geometry.scene(), s.filter);
            },
        .make =
            [](const IntegratorSetup& s) {
              return std::make_unique<ExactRenderer>(s.geometry.scene(), s.settings.width,
                                                     s.settings.height, s.settings.shutter,
                                                     s.filter, s.tolerance);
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
  return entry.make(setup);
}

}  // namespace shutter
