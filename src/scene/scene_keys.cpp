#include "scene/scene_keys.h"

#include <algorithm>

#include "scene/key_table.h"
#include "scene/nearest_name.h"

namespace granbox::scene_detail {

const std::vector<TableSchema>& scene_schema() {
  static const std::vector<TableSchema> schema = [] {
    std::vector<TableSchema> list;
    for (const SceneTable& t : scene_tables()) list.push_back({t.path, t.keys, t.tables});
    return list;
  }();
  return schema;
}

namespace {

const TableSchema* find_schema(std::string_view path) {
  for (const TableSchema& t : scene_schema()) {
    if (t.path == path) return &t;
  }
  return nullptr;
}

std::string join(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

bool contains(const std::vector<std::string_view>& list, std::string_view name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

[[noreturn]] void refuse_unknown(const TableSchema& schema, const std::string& dotted,
                                 const toml::key& key, const toml::node& node,
                                 const Locator& locator) {
  std::vector<std::string_view> candidates = schema.keys;
  for (std::string_view t : schema.tables) {
    if (t != "*") candidates.push_back(t);
  }
  std::string message =
      std::string(node.is_table() ? "unknown table '" : "unknown key '") + dotted + "'";
  const std::string suggestion = nearest_name(key.str(), candidates);
  if (!suggestion.empty()) {
    message += "; did you mean '" + suggestion + "'?";
  } else {
    std::string list;
    for (std::string_view c : candidates) list += (list.empty() ? "" : ", ") + std::string(c);
    message += "; valid here: " + list;
  }
  const toml::source_region& where = key.source().begin.line ? key.source() : node.source();
  locator.fail(dotted, where, message);
}

void check_table(const toml::table& table, const TableSchema& schema, const std::string& prefix,
                 const Locator& locator) {
  for (auto&& [key, node] : table) {
    const std::string dotted = join(prefix, key.str());
    if (contains(schema.keys, key.str())) continue;  // value types are checked when read
    const bool named_table = contains(schema.tables, key.str());
    if (!named_table && !contains(schema.tables, "*")) {
      refuse_unknown(schema, dotted, key, node, locator);
    }
    if (!node.is_table()) {
      locator.fail(dotted, node.source(), "expected a table, got " + describe_type(node));
    }
    const std::string child_path = join(std::string(schema.path), named_table ? key.str() : "*");
    check_table(*node.as_table(), *find_schema(child_path), dotted, locator);
  }
}

}  // namespace

void check_known_keys(const toml::table& root, const Locator& locator) {
  check_table(root, *find_schema(""), "", locator);
}

}  // namespace granbox::scene_detail
