#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace shutter {

// Each command registers its subcommand and returns the action to run once parsing succeeded.
using CommandAction = std::function<void()>;

void add_render_command(CLI::App& app, CommandAction& action);
void add_encode_command(CLI::App& app, CommandAction& action);
void add_montage_command(CLI::App& app, CommandAction& action);
void add_samples_command(CLI::App& app, CommandAction& action);
void add_convergence_command(CLI::App& app, CommandAction& action);
void add_compare_command(CLI::App& app, CommandAction& action);
void add_analyze_command(CLI::App& app, CommandAction& action);
// `analyze propeller`, a subcommand of analyze (analyze_propeller.cpp).
void add_analyze_propeller(CLI::App& analyze, CommandAction& action);
void add_bench_command(CLI::App& app, CommandAction& action);
void add_export_command(CLI::App& app, CommandAction& action);

}  // namespace shutter
