#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/named_table.h"
#include "filter/pixel_filter.h"
#include "render/adaptive_settings.h"
#include "render/frame_integrator.h"
#include "render/frame_renderer.h"
#include "render/scene_geometry.h"
#include "sampling/pattern.h"

namespace shutter {

// The one settings object every integrator is made from: what `render` and `bench` configure.
struct IntegratorSetup {
  const SceneGeometry& geometry;  // the scene, and its Embree geometry
  const Pattern& pattern;
  const PixelFilter& filter;
  RenderSettings settings;  // resolution, samples per pixel, seed, shutter
  AdaptiveSettings adaptive;
  double tolerance = 1e-5;  // the exact integrator's, per pixel and moving part
  double taa_blend = 0.1;   // the taa integrator's weight of each new frame in its history
};

// An integrator (or a refiner of the adaptive one): its name and help line for the CLI, why it
// cannot render a setup ("" when it can: the filters, cameras and objects it supports), and
// how to make it.
struct IntegratorEntry {
  std::string name;
  std::string help;
  bool uses_pattern = true;      // whether --pattern means anything to it
  bool maps_refinement = false;  // whether it fills FrameStats::refinement_map
  bool traces_rays = true;       // whether it builds Embree's scene of each frame's motion
  std::function<std::string(const IntegratorSetup&)> unsupported;
  // Why it cannot write the passes settings.passes asks for ("" when it can).
  std::function<std::string(const IntegratorSetup&)> passes_unsupported;
  std::function<std::unique_ptr<FrameIntegrator>(const IntegratorSetup&)> make;
};

const NamedTable<IntegratorEntry>& integrators();  // --integrator
const NamedTable<IntegratorEntry>& refiners();     // --refiner, of the adaptive integrator

// The integrator `name` made for the setup; InputError for an unknown name or when the
// integrator cannot render the setup or write its passes, with the reason.
std::unique_ptr<FrameIntegrator> make_integrator(const std::string& name,
                                                 const IntegratorSetup& setup);

}  // namespace shutter
