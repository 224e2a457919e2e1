#include "scene/scene_io.h"

namespace granbox {
// Placeholder until the TOML reader lands: returns the defaults.
Scene read_scene_file(const std::string& path, const std::vector<std::string>&) {
  Scene s;
  s.source_path = path;
  return s;
}
Scene read_scene_string(const std::string&, const std::string& source_name,
                        const std::vector<std::string>&) {
  Scene s;
  s.source_path = source_name;
  return s;
}
std::string write_scene_toml(const Scene&) { return ""; }
}  // namespace granbox
