#include "scene/scene_reader.h"

#include "scene/engine_catalogue.h"
#include "scene/key_table.h"
#include "scene/scene_materials.h"

namespace granbox::scene_detail {
namespace {

// The chosen engine's checks (engine_catalogue.h: periodic support, its own rules such as the
// dem time step), refused at the line of the key at fault; a key the file does not give is
// refused at run.engine, since the engine choice makes its default wrong.
void check_engine(const Section& doc, const Scene& scene) {
  const SceneFindings findings = check_scene_for_engine(scene);
  if (findings.refusals.empty()) return;
  const SceneFinding& f = findings.refusals.front();
  for (const std::string& key : {f.key, f.also}) {
    if (key.empty()) continue;
    Section table = doc;
    std::string_view rest = key;
    for (std::size_t dot; (dot = rest.find('.')) != std::string_view::npos;
         rest.remove_prefix(dot + 1))
      table = table.sub(rest.substr(0, dot));
    if (table.has(rest)) table.fail(rest, f.message);
  }
  std::string_view rest = f.key;
  rest.remove_prefix(rest.rfind('.') == std::string_view::npos ? 0 : rest.rfind('.') + 1);
  doc.sub("run").fail_at(
      "engine", f.key, f.message + "; the default " + std::string(rest) + " applies: set " + f.key);
}

}  // namespace

Scene scene_from_table(const toml::table& root, const Locator& locator,
                       const std::string& base_directory) {
  Scene scene;
  const Section doc(locator, &root, "");
  MaterialTable materials(scene);
  const ReadContext context{scene, materials, base_directory};
  materials.read(doc.sub("materials"), context);
  for (const SceneTable& t : scene_tables()) {
    Section table = doc;
    std::string_view rest = t.path;
    while (!rest.empty()) {
      const std::size_t dot = rest.find('.');
      table = table.sub(rest.substr(0, dot));
      rest.remove_prefix(dot == std::string_view::npos ? rest.size() : dot + 1);
    }
    t.read(table, scene, context);
  }
  check_engine(doc, scene);
  return scene;
}

}  // namespace granbox::scene_detail
