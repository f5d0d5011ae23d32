#include <memory>
#include <optional>

#include "app/blender_export.h"
#include "app/commands.h"
#include "app/option_checks.h"
#include "io/output_check.h"
#include "io/whole_file.h"
#include "objects/scene_loader.h"

namespace shutter {

namespace {

struct ExportOptions {
  std::string scene;
  std::string to = "blender";
  std::string output;
  std::optional<double> shutter_angle;
};

void run_export(const ExportOptions& o) {
  check_can_write("-o", o.output);
  const Scene scene = load_scene(o.scene);
  const double angle = o.shutter_angle.value_or(scene.animation.shutter_angle);
  write_whole_file(o.output, blender_scene_script(scene, Shutter::from_angle(angle)));
}

}  // namespace

void add_export_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write a script that builds the scene in another renderer (docs/cycles.md)");
  cmd->add_option("scene", o->scene, "Scene file (TOML)")->required();
  cmd->add_option("--to", o->to, "The renderer: blender (Cycles)")
      ->check(CLI::IsMember({"blender"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "The script to write: scene.py")->required();
  cmd->add_option("--shutter-angle", o->shutter_angle,
                  "Shutter angle in degrees (default: the scene's)")
      ->check(number_in(0.0, 360.0));
  cmd->callback([&action, o] { action = [o] { run_export(*o); }; });
}

}  // namespace shutter
