// write_scene_toml: the resolved Scene as a commented TOML document (every key), from the rows
// of scene_tables.cpp.
#include "scene/key_table.h"
#include "scene/scene_io.h"

namespace granbox {

std::string write_scene_toml(const Scene& s) {
  scene_detail::TomlWriter w;
  w.raw("# granbox scene, fully resolved (SI units; keys: docs/scene-format.md)\n");
  if (!s.source_path.empty()) w.raw("# read from " + scene_detail::quoted(s.source_path) + "\n");
  for (const scene_detail::SceneTable& t : scene_detail::scene_tables()) t.write(w, s);
  return w.str();
}

}  // namespace granbox
