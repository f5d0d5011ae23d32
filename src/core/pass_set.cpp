#include "core/pass_set.h"

namespace shutter {

const NamedTable<PassKind>& pass_kinds() {
  static const NamedTable<PassKind> table(
      "--passes",
      {{"beauty", "the image (R, G, B), always written", nullptr},
       {"vectors", "motion to the next and from the previous frame: forward.u/v, backward.u/v "
                   "and Blender's Vector.X/Y/Z/W",
        &PassSet::vectors},
       {"cryptomatte", "each part's coverage as Cryptomatte 1.1.0 CryptoObject00-02 layers",
        &PassSet::cryptomatte},
       {"samples", "samples taken per pixel, samples.count", &PassSet::samples},
       {"depth", "the nearest surface's distance along the view, depth.Z (the sky 1e10): what "
                 "Blender's Vector Blur orders surfaces by",
        &PassSet::depth}});
  return table;
}

PassSet parse_passes(const std::string& list) {
  PassSet set;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const PassKind& kind = pass_kinds().at(list.substr(start, comma - start));
    if (kind.flag) set.*kind.flag = true;
    start = comma + 1;
  }
  return set;
}

std::string missing_passes(const PassSet& wanted, const PassSet& available) {
  std::string out;
  for (const PassKind& kind : pass_kinds()) {
    if (kind.flag && wanted.*kind.flag && !(available.*kind.flag)) {
      out += (out.empty() ? "" : ", ") + kind.name;
    }
  }
  return out;
}

}  // namespace shutter
