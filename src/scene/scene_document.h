#pragma once
// The steps from scene text to Scene, shared by the scene reader and the series reader
// (sweep.h): parse, apply --set overrides, merge tables, check keys, read.
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "core/scene.h"
#include "scene/toml_access.h"

namespace granbox::scene_detail {

// Parses TOML text; a syntax error is an InputError with the file and line.
toml::table parse_document(const std::string& text, const Locator& locator);

// Moves every value of `from` into `into`, merging tables key by key. Moved nodes keep their
// source (file line, or the --set marker that gives their messages line 0).
void merge(toml::table& into, toml::table& from);

// Applies one --set "dotted.key=value" override (a TOML value) to the document.
void apply_override(toml::table& root, const std::string& text, const Locator& locator);

// Applies the overrides, refuses unknown keys and reads the document into a validated Scene
// whose source_path is source_name (relative packing files resolve against its directory).
Scene scene_from_document(toml::table& root, const Locator& locator, const std::string& source_name,
                          const std::vector<std::string>& overrides);

}  // namespace granbox::scene_detail
