#pragma once
// The keys a scene file may hold (docs/scene-format.md), and the unknown-key check.
#include <toml++/toml.h>

#include <string>
#include <string_view>
#include <vector>

#include "scene/toml_access.h"

namespace granbox::scene_detail {

// One table of the scene format: its dotted path ("materials.*" matches any material
// name), its value keys and its sub-tables (made from the rows of scene_tables.cpp).
struct TableSchema {
  std::string_view path;                 // dotted path, "" for the document root
  std::vector<std::string_view> keys;    // value keys
  std::vector<std::string_view> tables;  // sub-table names ("*": any name)
};

// Every table of the format, root first.
const std::vector<TableSchema>& scene_schema();

// Refuses the first key or table of the document that the format does not know, with the
// nearest valid name as a suggestion.
void check_known_keys(const toml::table& root, const Locator& locator);

}  // namespace granbox::scene_detail
