#pragma once

#include <sstream>
#include <string>

#include "core/error.h"

namespace shutter {

// Reads an option's value of comma-separated numbers ("3,4" or "0,0,160,90") into *out...;
// anything else is an InputError naming the option.
template <class... T>
void parse_numbers(const std::string& option, const std::string& text, T*... out) {
  std::istringstream in(text);
  char comma;
  bool ok = true, first = true;
  ((ok = ok && (first || (in >> comma && comma == ',')) && (in >> *out), first = false), ...);
  if (!ok || !in.eof()) {
    throw InputError(option + " " + text + ": expected " + std::to_string(sizeof...(T)) +
                     " comma-separated numbers");
  }
}

}  // namespace shutter
