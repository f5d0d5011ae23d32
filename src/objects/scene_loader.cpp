#include "objects/scene_loader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "filter/shutter_curve.h"
#include "objects/object_kinds.h"
#include "scene/scene_limits.h"
#include "scene/scene_text_guard.h"
#include "scene/toml_reader.h"

namespace shutter {

namespace {

// A rolling order needs its skew, given even where it is 0: a rolling shutter that silently
// reads its lines all at once is a typo's result more often than a choice.
Readout read_readout(TomlReader& t) {
  Readout r;
  r.order = t.choice("rolling_shutter", r.order, readout_orders().names());
  if (r.order != "none" && !t.has("rolling_duration")) {
    t.fail("rolling_shutter",
           "needs rolling_duration, the readout's share of the frame "
           "interval from 0 to 1");
  }
  r.skew = t.number("rolling_duration", r.skew, 0, 1);
  if (const std::string why = readout_problem(r, "rolling_shutter", "rolling_duration");
      !why.empty()) {
    t.fail("rolling_duration", why);
  }
  return r;
}

CameraDesc read_camera(TomlReader& t) {
  CameraDesc c;
  auto resolution = t.pair("resolution", {640, 360}, 1, max_dimension);
  if (resolution[0] != std::floor(resolution[0]) || resolution[1] != std::floor(resolution[1])) {
    t.fail("resolution", "must be two whole numbers [width, height]");
  }
  c.width = static_cast<int>(resolution[0]);
  c.height = static_cast<int>(resolution[1]);
  c.velocity = t.vec3("velocity", {}, world_limit);
  if (t.choice("type", "orthographic", {"orthographic", "pinhole"}) == "orthographic") {
    OrthographicProjection o;
    auto center = t.pair("center", {0, 0}, -world_limit, world_limit);
    o.center_x = center[0];
    o.center_y = center[1];
    o.height = t.number("height", o.height, 1e-6, world_limit);
    c.projection = o;
  } else {
    PinholeProjection p;
    p.position = t.vec3("position", p.position, world_limit);
    p.look_at = t.vec3("look_at", p.look_at, world_limit);
    p.up = t.vec3("up", p.up, world_limit);
    p.fov_degrees = t.number("fov", p.fov_degrees, 0.01, 179);
    const Vec3 forward = p.look_at - p.position;
    if (length(forward) < 1e-9) t.fail("look_at", "must differ from position");
    // The sine of the angle between up and the view, which is NaN for a zero up vector and 0
    // when the cross product underflows: both refused, as a parallel up is.
    const double sine = length(cross(forward, p.up)) / (length(forward) * length(p.up));
    if (!(sine > 1e-9)) {
      t.fail("up", "must be a non-zero vector not parallel to the viewing direction");
    }
    c.projection = p;
  }
  c.readout = read_readout(t);
  t.finish();
  return c;
}

AnimationDesc read_animation(TomlReader& t) {
  AnimationDesc a;
  a.fps = t.number("fps", a.fps, 0.001, 1000);
  a.frames = static_cast<int>(t.integer("frames", a.frames, 1, max_frames));
  a.shutter_angle = t.number("shutter_angle", a.shutter_angle, 0, 360);
  a.shutter_curve = t.pairs("shutter_curve", max_curve_points);
  if (!a.shutter_curve.empty()) {
    if (const auto problem = ShutterCurve::problem(curve_points(a.shutter_curve))) {
      t.fail_element("shutter_curve", std::min(problem->point, a.shutter_curve.size() - 1),
                     problem->message);
    }
  }
  t.finish();
  return a;
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& source_name) {
  check_scene_text(text, source_name);
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source_name << ":" << e.source().begin.line << ":" << e.source().begin.column
      << ": syntax error: " << e.description();
    throw InputError(s.str());
  }
  TomlReader top(root, source_name, "");
  Scene scene;
  scene.source = source_name;
  if (auto camera = top.table("camera")) scene.camera = read_camera(*camera);
  if (auto animation = top.table("animation")) scene.animation = read_animation(*animation);
  scene.background = top.color("background", scene.background);
  for (const ObjectKind& kind : object_kinds()) {
    for (auto& t : top.tables(kind.name)) {
      if (scene.objects.size() == max_objects) {
        t.fail("", "one object too many: a scene holds at most " + std::to_string(max_objects));
      }
      scene.objects.push_back(kind.read(t));
    }
  }
  top.finish();
  if (scene.objects.empty()) {
    std::string kinds;
    for (const ObjectKind& kind : object_kinds()) {
      kinds += (kinds.empty() ? "[[" : ", [[") + kind.name + "]]";
    }
    top.fail("", "the scene has no objects (" + kinds + "): nothing to render");
  }
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error)) {
    throw InputError(path.string() + ": not a scene file (a directory, or not a regular file)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open scene file");
  std::string text;
  text.resize(max_scene_bytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_scene_bytes) {
    throw InputError(path.string() + ": scene file larger than " + std::to_string(max_scene_bytes) +
                     " bytes");
  }
  return parse_scene(text, path.string());
}

}  // namespace shutter
