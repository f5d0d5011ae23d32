#include "app/cli.h"

#include <iostream>

#include "app/commands.h"
#include "app/parse_error_text.h"
#include "core/error.h"

namespace shutter {

int run_cli(int argc, char** argv) {
  CLI::App app{"shutter: an animation renderer about alias, and how to beat it", "shutter"};
  app.set_version_flag("--version", SHUTTER_VERSION);
  // Every option's help shows its default, in every subcommand made after this.
  app.option_defaults()->always_capture_default();
  app.require_subcommand(1);
  CommandAction action;
  add_render_command(app, action);
  add_encode_command(app, action);
  add_montage_command(app, action);
  add_samples_command(app, action);
  add_convergence_command(app, action);
  add_compare_command(app, action);
  add_analyze_command(app, action);
  add_bench_command(app, action);
  add_export_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that succeed; every other is bad input, status 2.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "shutter: " << parse_error_text(app, e)
              << "\nshutter: see --help for the options\n";
    return 2;
  }
  try {
    action();
    return 0;
  } catch (const Stopped& e) {
    std::cerr << "shutter: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const CheckFailed& e) {
    std::cerr << "shutter: " << e.what() << "\n";
    return 3;
  } catch (const InputError& e) {
    std::cerr << "shutter: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "shutter: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace shutter
