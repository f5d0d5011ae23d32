#include "app/blender_export.h"

#include <algorithm>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/error.h"
#include "core/named_table.h"
#include "objects/fence.h"
#include "objects/wheel.h"
#include "render/part.h"

namespace shutter {

namespace {

nlohmann::json rgb(const Color& c) { return {c.r, c.g, c.b}; }
nlohmann::json xyz(const Vec3& v) { return {v.x, v.y, v.z}; }

// How each object kind is described to the script; a kind without an entry is refused.
struct BlenderKind {
  std::string name;
  std::string help;
  std::function<nlohmann::json(const SceneObject&, const Scene&)> describe;
};

nlohmann::json describe_wheel(const SceneObject& object, const Scene& scene) {
  const auto& w = dynamic_cast<const Wheel&>(object);
  return {{"center", {w.center_x, w.center_y}},
          {"radius", w.radius},
          {"rim_width", w.rim_width},
          {"hub_radius", w.hub_radius},
          {"spokes", w.spokes},
          {"spoke_width", w.spoke_width},
          {"spoke_outer_x", w.spoke_outer_x()},
          {"rim_color", rgb(w.rim_color)},
          {"spoke_color", rgb(w.spoke_color)},
          {"hub_color", rgb(w.hub_color)},
          {"phase", w.phase_degrees * std::numbers::pi / 180},
          {"speed_start", w.speed_start},
          {"acceleration", (w.speed_end - w.speed_start) / scene.duration()}};
}

nlohmann::json describe_fence(const SceneObject& object, const Scene&) {
  const auto& f = dynamic_cast<const Fence&>(object);
  return {{"pickets", f.pickets},   {"picket_width", f.picket_width}, {"spacing", f.spacing},
          {"height", f.height},     {"origin", xyz(f.origin)},        {"direction", xyz(f.direction)},
          {"velocity", f.velocity}, {"color", rgb(f.color)}};
}

const NamedTable<BlenderKind>& blender_kinds() {
  static const NamedTable<BlenderKind> table(
      "export", {{"wheel", "hub, rim and turning spokes", describe_wheel},
                 {"fence", "sliding pickets", describe_fence}});
  return table;
}

nlohmann::json describe_camera(const Scene& scene) {
  const CameraDesc& c = scene.camera;
  nlohmann::json out = {{"velocity", xyz(c.velocity)}};
  if (const auto* o = std::get_if<OrthographicProjection>(&c.projection)) {
    double top = 0;
    for (const auto& object : scene.objects) {
      if (const auto* f = dynamic_cast<const Fence*>(object.get())) top = std::max(top, f->origin.z);
    }
    out.update({{"type", "orthographic"},
                {"center", {o->center_x, o->center_y}},
                {"height", o->height},
                {"top_z", top}});
  } else {
    const auto& p = std::get<PinholeProjection>(c.projection);
    out.update({{"type", "pinhole"},
                {"position", xyz(p.position)},
                {"look_at", xyz(p.look_at)},
                {"up", xyz(p.up)},
                {"fov", p.fov_degrees}});
  }
  return out;
}

// Cycles' shutter: how long it is open, in frames from the frame's instant (its motion blur
// position START).
double cycles_shutter(const Scene& scene, const Shutter& shutter) {
  const std::string refused = scene.source + ": shutter export --to blender: ";
  if (scene.camera.readout.rolls()) {
    // Mapped onto Cycles' rolling shutter as docs/rolling-shutter.md says, the propeller's
    // blade edges land a pixel off the exact reference's, as if Cycles timed each pixel row
    // as a whole: not exported until that is understood (docs/cycles.md).
    throw InputError(refused + "a rolling shutter is not exported: Cycles' does not match the "
                               "exact reference's (docs/cycles.md)");
  }
  if (!shutter.uniform()) {
    throw InputError(refused + "only the box shutter is exported: Cycles' shutter curve is "
                               "sampled differently from shutter's shapes");
  }
  if (shutter.open() != 0) {
    throw InputError(refused + "the exported shutter opens at the frame's instant, as an angle's "
                               "does; this one opens at " + std::to_string(shutter.open()) +
                     " of a frame interval");
  }
  return shutter.close();
}

}  // namespace

std::string blender_scene_script(const Scene& scene, const Shutter& shutter) {
  const double shutter_length = cycles_shutter(scene, shutter);
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = *scene.objects[i];
    if (!blender_kinds().contains(object.kind())) {
      throw InputError(scene.source + ": shutter export --to blender: " + scene.label(i) +
                       " is a " + std::string(object.kind()) + ", which is not exported (" +
                       join(blender_kinds().names()) + " are)");
    }
    nlohmann::json described = blender_kinds().at(object.kind()).describe(object, scene);
    described["kind"] = object.kind();
    described["label"] = matte_name(scene.label(i));
    objects.push_back(std::move(described));
  }
  const nlohmann::json description = {{"source", scene.source},
                                      {"width", scene.camera.width},
                                      {"height", scene.camera.height},
                                      {"fps", scene.animation.fps},
                                      {"frames", scene.animation.frames},
                                      {"shutter", shutter_length},
                                      {"background", rgb(scene.background)},
                                      {"camera", describe_camera(scene)},
                                      {"objects", objects}};
  return "# Written by `shutter export --to blender` from " + scene.source +
         ": the scene for Blender's Cycles.\nimport json\n\nSCENE = json.loads(r\"\"\"" +
         description.dump() + "\"\"\")\n" + blender_scene_builder();
}

}  // namespace shutter
