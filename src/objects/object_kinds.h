#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/named_table.h"
#include "scene/scene_object.h"
#include "scene/toml_reader.h"

namespace shutter {

// A kind of scene object: the name of its array of tables in a scene file ([[wheel]]), a help
// line, and how to read one table into an object.
struct ObjectKind {
  std::string name;
  std::string help;
  std::function<std::unique_ptr<SceneObject>(TomlReader&)> read;
};

// Every kind the scene loader knows, in the order it reads them (and so the order of object
// ids and of the frame scene's geometry).
const NamedTable<ObjectKind>& object_kinds();

}  // namespace shutter
