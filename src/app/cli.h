#pragma once

namespace shutter {

// The shutter command line. Returns the process exit status: 0 on success, 2 for input the
// user can fix (the message says what and where), 3 for a requested check that failed
// (compare --max-rmse), 1 for anything else.
int run_cli(int argc, char** argv);

}  // namespace shutter
