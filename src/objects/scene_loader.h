#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace shutter {

// Reads a scene from TOML (the format is in README.md). Every problem is an InputError whose
// message starts "file:line:column: key:", so a user can go straight to it. Files larger than
// max_scene_bytes are refused before parsing.
Scene load_scene(const std::filesystem::path& path);
Scene parse_scene(std::string_view text, const std::string& source_name);

inline constexpr std::size_t max_scene_bytes = 1 << 20;

}  // namespace shutter
