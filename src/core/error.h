#pragma once

#include <stdexcept>
#include <string>

namespace shutter {

// An error the user can fix (bad scene, bad option, unwritable path). The app prints its
// message alone and exits with status 2; any other exception is a bug and exits with 1.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A check the user asked for did not pass (shutter compare --max-rmse): exit status 3, so
// scripts can tell it from bad input.
class CheckFailed : public std::runtime_error {
 public:
  explicit CheckFailed(const std::string& message) : std::runtime_error(message) {}
};

// The user stopped the run with a signal: exit status 128 + the signal, as a shell reports it.
class Stopped : public std::runtime_error {
 public:
  Stopped(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace shutter
