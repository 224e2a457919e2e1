#include "scene/scene_io.h"

#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engines/registry.h"
#include "scene/scene_document.h"
#include "scene/scene_keys.h"
#include "scene/scene_reader.h"
#include "scene/toml_access.h"

namespace granbox {
namespace {

using scene_detail::Locator;

}  // namespace

Scene read_scene_string(const std::string& text, const std::string& source_name,
                        const std::vector<std::string>& overrides) {
  const Locator locator(source_name);
  toml::table root = scene_detail::parse_document(text, locator);
  if (const toml::node* sweep = root.get("sweep")) {
    const toml::source_region& where = root.find("sweep")->first.source().begin.line
                                           ? root.find("sweep")->first.source()
                                           : sweep->source();
    locator.fail("sweep", where,
                 "this file is a series (it has a [sweep] table): run its cases with "
                 "'granbox sweep', list them with 'granbox check'");
  }
  return scene_detail::scene_from_document(root, locator, source_name, overrides);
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
