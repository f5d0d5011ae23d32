#include "scene/scene_loader.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "scene/scene_characters.h"
#include "scene/toml_reader.h"

namespace shutter {

namespace {

// Bounds that keep a hostile file from asking for unbounded memory or time. World coordinates
// beyond a million units lose the float precision Embree works in.
constexpr double world_limit = 1e6;
constexpr std::int64_t max_dimension = 8192;
constexpr std::int64_t max_frames = 1'000'000;
constexpr double max_speed = 1000;  // revolutions per second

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
    if (length(cross(forward, p.up)) < 1e-9 * length(forward) * length(p.up)) {
      t.fail("up", "must not be parallel to the viewing direction");
    }
    c.projection = p;
  }
  t.finish();
  return c;
}

AnimationDesc read_animation(TomlReader& t) {
  AnimationDesc a;
  a.fps = t.number("fps", a.fps, 0.001, 1000);
  a.frames = static_cast<int>(t.integer("frames", a.frames, 1, max_frames));
  a.shutter_angle = t.number("shutter_angle", a.shutter_angle, 0, 360);
  t.finish();
  return a;
}

WheelDesc read_wheel(TomlReader& t, double duration) {
  WheelDesc w;
  auto center = t.pair("center", {0, 0}, -world_limit, world_limit);
  w.center_x = center[0];
  w.center_y = center[1];
  w.radius = t.number("radius", w.radius, 1e-6, world_limit);
  w.rim_width = t.number("rim_width", w.rim_width, 1e-9, world_limit);
  if (w.rim_width >= w.radius) t.fail("rim_width", "must be less than radius");
  w.hub_radius = t.number("hub_radius", w.hub_radius, 1e-9, world_limit);
  w.spokes = static_cast<int>(t.integer("spokes", w.spokes, 1, 1024));
  w.spoke_width = t.number("spoke_width", w.spoke_width, 1e-9, world_limit);
  if (w.spoke_width >= 2 * w.rim_inner_radius()) {
    t.fail("spoke_width", "must be less than the rim's inner diameter");
  }
  if (w.spoke_outer_x() <= w.hub_radius) {
    t.fail("hub_radius", "leaves no room for spokes between the hub and the rim");
  }
  // Neighbouring spokes meet first at the hub; keep them apart so no two parts overlap.
  if (w.spokes >= 3 &&
      0.5 * w.spoke_width >= w.hub_radius * std::tan(std::numbers::pi / w.spokes)) {
    t.fail("spoke_width", "is too wide: neighbouring spokes would overlap at the hub");
  }
  w.rim_color = t.color("rim_color", w.rim_color);
  w.spoke_color = t.color("spoke_color", w.spoke_color);
  w.hub_color = t.color("hub_color", w.hub_color);
  if (t.has("speed") && t.has("speed_ramp")) {
    t.fail("speed_ramp", "give either speed or speed_ramp, not both");
  }
  const double speed = t.number("speed", 0, -max_speed, max_speed);
  auto ramp = t.pair("speed_ramp", {speed, speed}, -max_speed, max_speed);
  w.speed_start = ramp[0];
  w.speed_end = ramp[1];
  w.duration = duration;
  w.phase_degrees = t.number("phase", 0, -360, 360);
  t.finish();
  return w;
}

FenceDesc read_fence(TomlReader& t) {
  FenceDesc f;
  f.pickets = static_cast<int>(t.integer("pickets", f.pickets, 1, 100'000));
  f.picket_width = t.number("picket_width", f.picket_width, 1e-9, world_limit);
  f.spacing = t.number("spacing", f.spacing, 1e-9, world_limit);
  if (f.spacing <= f.picket_width) t.fail("spacing", "must exceed picket_width (pickets overlap)");
  f.height = t.number("height", f.height, 1e-9, world_limit);
  f.origin = t.vec3("origin", f.origin, world_limit);
  f.direction = t.vec3("direction", f.direction, world_limit);
  if (std::abs(f.direction.y) > 1e-12 || length(f.direction) < 1e-9) {
    t.fail("direction", "must be a non-zero horizontal vector [x, 0, z]");
  }
  f.direction = normalize(f.direction);
  f.velocity = t.number("velocity", f.velocity, -world_limit, world_limit);
  f.color = t.color("color", f.color);
  t.finish();
  return f;
}

CheckerboardDesc read_checkerboard(TomlReader& t) {
  CheckerboardDesc c;
  c.check_size = t.number("check_size", c.check_size, 1e-6, world_limit);
  c.elevation = t.number("elevation", c.elevation, -world_limit, world_limit);
  c.extent = t.number("extent", c.extent, 0, world_limit);
  c.colors[0] = t.color("color_a", c.colors[0]);
  c.colors[1] = t.color("color_b", c.colors[1]);
  t.finish();
  return c;
}

}  // namespace

Scene parse_scene(std::string_view text, const std::string& source_name) {
  check_scene_characters(text, source_name);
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
  const double duration = scene.animation.frames / scene.animation.fps;
  for (auto& t : top.tables("wheel")) scene.wheels.push_back(read_wheel(t, duration));
  for (auto& t : top.tables("fence")) scene.fences.push_back(read_fence(t));
  for (auto& t : top.tables("checkerboard")) scene.checkerboards.push_back(read_checkerboard(t));
  top.finish();
  if (scene.wheels.size() + scene.fences.size() + scene.checkerboards.size() > 64) {
    top.fail("", "at most 64 objects in a scene");
  }
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open scene file");
  std::string text;
  text.resize(max_scene_bytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > max_scene_bytes) {
    throw InputError(path.string() + ": scene file larger than " +
                     std::to_string(max_scene_bytes) + " bytes");
  }
  return parse_scene(text, path.string());
}

}  // namespace shutter
