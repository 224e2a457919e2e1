#include "scene/scene_document.h"

#include <filesystem>

#include "scene/scene_keys.h"
#include "scene/scene_reader.h"

namespace granbox::scene_detail {

toml::table parse_document(const std::string& text, const Locator& locator) {
  try {
    return toml::parse(text, locator.file());
  } catch (const toml::parse_error& error) {
    locator.fail("", static_cast<int>(error.source().begin.line),
                 "malformed TOML: " + std::string(error.description()));
  }
}

// Moves every value of `from` into `into`, merging tables key by key; the moved nodes keep
// their --set source, which gives their messages line 0.
void merge(toml::table& into, toml::table& from) {
  for (auto&& [key, node] : from) {
    toml::node* existing = into.get(key.str());
    if (existing && existing->is_table() && node.is_table()) {
      merge(*existing->as_table(), *node.as_table());
      continue;
    }
    std::move(node).visit([&, &k = key](auto&& value) {
      into.insert_or_assign(k, std::forward<decltype(value)>(value));
    });
  }
}

void apply_override(toml::table& root, const std::string& text, const Locator& locator) {
  const std::size_t equals = text.find('=');
  std::string key = equals == std::string::npos ? text : text.substr(0, equals);
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  if (equals == std::string::npos || key.empty() || text.find('\n') != std::string::npos) {
    locator.fail(key, 0, "--set '" + text + "': expected dotted.key=value");
  }
  toml::table patch;
  try {
    patch = toml::parse(text, kOverrideSource);
  } catch (const toml::parse_error& error) {
    locator.fail(key, 0,
                 "--set '" + text + "': " + std::string(error.description()) +
                     " (the value is TOML: strings need quotes, e.g. run.engine=\"dem\")");
  }
  merge(root, patch);
}

Scene scene_from_document(toml::table& root, const Locator& locator, const std::string& source_name,
                          const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) apply_override(root, o, locator);
  check_known_keys(root, locator);
  const std::string base_directory = std::filesystem::path(source_name).parent_path().string();
  Scene scene = scene_from_table(root, locator, base_directory);
  scene.source_path = source_name;
  return scene;
}

}  // namespace granbox::scene_detail
