#pragma once

#include <string>

namespace shutter {

// What a shell command did: its exit status (-1 if it did not exit normally), everything it
// wrote to stdout and stderr, in order, and the wall-clock seconds from its start to its exit.
struct ChildProcess {
  int status = -1;
  std::string output;
  double seconds = 0;
};

// Runs `shell_command` with /bin/sh, its stderr with its stdout, and waits for it.
ChildProcess run_child_process(const std::string& shell_command);

}  // namespace shutter
