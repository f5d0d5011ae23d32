#pragma once

#include <string>

#include "filter/shutter_curve.h"

namespace shutter {

// A shutter curve from a CSV file of `tau,weight` lines, as a measurement exports it: blank
// lines, # comments and one header line before the numbers are allowed. Anything else, and a
// list that is no curve (ShutterCurve::problem), is an InputError naming the file and line.
ShutterCurve read_shutter_curve(const std::string& path);

}  // namespace shutter
