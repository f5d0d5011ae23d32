#include "scene/readout.h"

namespace shutter {

const NamedTable<ReadoutOrder>& readout_orders() {
  static const NamedTable<ReadoutOrder> table(
      "--rolling-shutter",
      {{"none", "a global shutter: every point of the film at once", 0, 0, 0},
       {"top-to-bottom", "rows one after another from the top, as most CMOS sensors read", 0, 0, 1},
       {"bottom-to-top", "rows from the bottom up (a sensor mounted upside down)", 1, 0, -1},
       {"left-to-right", "columns from the left (a sensor turned a quarter turn)", 0, 1, 0},
       {"right-to-left", "columns from the right", 1, -1, 0}});
  return table;
}

std::string readout_problem(const Readout& readout, const std::string& order_key,
                            const std::string& skew_key) {
  if (readout.order != "none" || readout.skew == 0) return "";
  std::vector<std::string> rolling;
  for (const ReadoutOrder& o : readout_orders()) {
    if (o.name != "none") rolling.push_back(o.name);
  }
  return skew_key + " needs " + order_key + ", one of " + join(rolling);
}

}  // namespace shutter
