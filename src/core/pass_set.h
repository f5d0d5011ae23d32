#pragma once

#include <string>

#include "core/named_table.h"

namespace shutter {

// Which compositing passes a render writes beside its beauty (docs/passes.md). The beauty is
// always written: it is the file's R, G, B.
struct PassSet {
  bool vectors = false;
  bool cryptomatte = false;
  bool samples = false;
  bool depth = false;

  bool any() const { return vectors || cryptomatte || samples || depth; }
  bool operator==(const PassSet&) const = default;
};

// A pass --passes can name, and the flag it sets (none for the beauty, always written).
struct PassKind {
  std::string name;
  std::string help;
  bool PassSet::*flag = nullptr;
};

const NamedTable<PassKind>& pass_kinds();

// "beauty,vectors,cryptomatte" as a set; InputError naming an unknown pass and the nearest
// valid one.
PassSet parse_passes(const std::string& list);

// The passes of `wanted` that `available` lacks, comma-separated ("" when none are missing).
std::string missing_passes(const PassSet& wanted, const PassSet& available);

}  // namespace shutter
