#include "objects/object_kinds.h"

#include "objects/checkerboard.h"
#include "objects/fence.h"
#include "objects/wheel.h"

namespace shutter {

namespace {

template <class Kind>
std::unique_ptr<SceneObject> read_as(TomlReader& table) {
  return std::make_unique<Kind>(Kind::read(table));
}

}  // namespace

const NamedTable<ObjectKind>& object_kinds() {
  static const NamedTable<ObjectKind> table(
      "object kind",
      {{"wheel", "a spoked wheel in the plane z = 0, turning", read_as<Wheel>},
       {"fence", "a row of pickets moving along its baseline", read_as<Fence>},
       {"checkerboard", "a checkered ground plane to the horizon", read_as<Checkerboard>}});
  return table;
}

}  // namespace shutter
