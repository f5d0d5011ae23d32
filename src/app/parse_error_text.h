#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace shutter {

// What to tell the user for a command-line error, in shutter's words where CLI11's mislead:
// an unknown option or command is named, with the nearest valid one ("render: unknown option
// --sp; did you mean --spp?"), where CLI11 says "The following arguments were not expected:
// 16 --sp", and a missing command lists the commands.
std::string parse_error_text(const CLI::App& app, const CLI::ParseError& error);

}  // namespace shutter
