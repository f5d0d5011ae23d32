#pragma once

#include <string>

#include "core/named_table.h"

namespace shutter {

// The order in which a sensor starts its lines' exposures. A film point's normalised position
// along the order is start + along_x·x/width + along_y·y/height, in [0, 1]: 0 for the first
// line, 1 for one past the last.
struct ReadoutOrder {
  std::string name;
  std::string help;
  double start, along_x, along_y;
};

// rolling_shutter, --rolling-shutter: "none" is the global shutter, every point at once.
const NamedTable<ReadoutOrder>& readout_orders();

// A rolling shutter: the point at normalised position p along the order opens its shutter
// skew·p of a frame interval after the first line does, and keeps the same open interval and
// shape. skew is the readout time from the first line's start to one past the last's, as a
// fraction of the frame interval (Android's SENSOR_ROLLING_SHUTTER_SKEW over the frame time).
struct Readout {
  std::string order = "none";
  double skew = 0;
  // Whether lines open at different times (Camera::rolling() for any camera).
  bool rolls() const { return order != "none" && skew > 0; }
};

// Why a readout cannot be: a skew without a rolling order ("" when it can be). The order's
// name and the skew's range are checked where they are read, by the scene file's choice and
// range and the options' checks. `order_key` and `skew_key` name the two in the message, as
// the scene file or the command line calls them.
std::string readout_problem(const Readout& readout, const std::string& order_key,
                            const std::string& skew_key);

}  // namespace shutter
