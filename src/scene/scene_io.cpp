#include "scene/scene_io.h"

#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engines/registry.h"
#include "scene/scene_keys.h"
#include "scene/scene_reader.h"
#include "scene/toml_access.h"

namespace granbox {
namespace {

using scene_detail::kOverrideSource;
using scene_detail::Locator;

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

std::string directory_of(const std::string& source_name) {
  return std::filesystem::path(source_name).parent_path().string();
}

}  // namespace

Scene read_scene_string(const std::string& text, const std::string& source_name,
                        const std::vector<std::string>& overrides) {
  const Locator locator(source_name);
  toml::table root = parse_document(text, locator);
  for (const std::string& o : overrides) apply_override(root, o, locator);
  scene_detail::check_known_keys(root, locator);
  Scene scene = scene_detail::scene_from_table(root, locator, directory_of(source_name));
  scene.source_path = source_name;
  return scene;
}

Scene read_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return read_scene_string(text.str(), path, overrides);
}

std::vector<std::string> scene_warnings(const Scene& scene) {
  std::vector<std::string> warnings;
  const EngineRow* row = find_engine(scene.run.engine);
  if (!row) return warnings;  // the reader refuses unknown engines; a scene built in code
  for (const SceneFinding& f : check_scene_for_engine(scene).warnings)
    warnings.push_back(f.message);
  const double dt = row->time_step(scene);
  if (scene.run.sample_interval < dt) {
    warnings.push_back(
        "run.sample_interval = " + scene_detail::format_plain(scene.run.sample_interval) +
        " s is shorter than the time step " + scene_detail::format_plain(dt) +
        " s: every step is sampled");
  }
  return warnings;
}

}  // namespace granbox
