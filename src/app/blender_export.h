#pragma once

#include <string>

#include "filter/shutter.h"
#include "scene/scene.h"

namespace shutter {

// A Blender (3.4) Python script that builds the scene for Cycles as shutter models it
// (docs/cycles.md): the same meshes (1024-sided circles), emission-only flat colours, the
// world the background's colour, the camera, the motion as drivers of the frame (so that
// Cycles' motion blur evaluates the true curve at its subframes), the shutter, a 1-pixel box
// filter, the Standard view transform and linear float EXR output. Run with
// `blender -b --factory-startup --python scene.py -- --output f_%04d.exr [--frames A-B]
// [--resolution WxH] [--spp N] [--sampler sobol|pmj] [--adaptive-threshold T] [--seed S]
// [--threads N]` it renders. InputError, with the reason, for what Cycles cannot be given the same way.
std::string blender_scene_script(const Scene& scene, const Shutter& shutter);

// The scene-independent part of the script: builds what its SCENE describes, then renders.
const char* blender_scene_builder();

}  // namespace shutter
