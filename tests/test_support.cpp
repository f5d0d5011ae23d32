#include "test_support.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include "objects/wheel.h"
#include "render/frame_renderer.h"
#include "sampling/pattern_factory.h"

namespace shutter::testing {

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("shutter-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

CommandResult run_shutter(const std::string& arguments, const std::string& setup) {
  return run_command(setup + " exec " + SHUTTER_BINARY + " " + arguments);
}

CommandResult run_command(const std::string& shell_command) {
  return run_child_process(shell_command);
}

Scene wheel_scene(double speed, int width, int height) {
  Scene scene;
  scene.source = "test-wheel";
  scene.camera.width = width;
  scene.camera.height = height;
  scene.camera.projection = OrthographicProjection{.height = 2.4};
  scene.animation = {.fps = 24, .frames = 8};
  scene.background = {0, 0, 0};
  Wheel wheel;
  wheel.spoke_width = 0.08;
  wheel.spoke_color = {1, 1, 1};
  wheel.rim_color = {1, 1, 1};
  wheel.hub_color = {1, 1, 1};
  wheel.speed_start = wheel.speed_end = speed;
  scene.add(wheel);
  return scene;
}

Image sobol_frame(const Scene& scene, const Shutter& shutter, std::int64_t frame, int spp) {
  EmbreeDevice device;
  const SceneGeometry geometry(device, scene);
  const auto pattern = make_pattern({.name = "sobol", .dims = 3});
  const BoxFilter box;
  RenderSettings settings;
  settings.width = scene.camera.width;
  settings.height = scene.camera.height;
  settings.samples_per_pixel = spp;
  settings.shutter = shutter;
  return FrameRenderer(geometry, *pattern, box, settings).render(frame);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace shutter::testing
