#pragma once
// Parsed TOML document -> validated Scene.
#include <toml++/toml.h>

#include <string>

#include "core/scene.h"
#include "scene/toml_access.h"

namespace granbox::scene_detail {

// Reads every section of `root` (already checked for unknown keys) over the Scene defaults,
// resolves the defaults that depend on other keys and refuses invalid values.
// base_directory: the directory relative packing files are resolved against.
Scene scene_from_table(const toml::table& root, const Locator& locator,
                       const std::string& base_directory);

}  // namespace granbox::scene_detail
