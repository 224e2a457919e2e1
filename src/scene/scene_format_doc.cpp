#include "scene/scene_format_doc.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/doc_blocks.h"
#include "scene/key_table.h"

namespace granbox {
namespace {

std::string cell(const std::string& text) {
  const bool code = !text.empty() && (text.front() == '"' || text.front() == '[');
  return code ? "`" + text + "`" : text;
}

const scene_detail::SceneTable& table_at(const std::string& path) {
  const scene_detail::SceneTable* t = scene_detail::find_scene_table(path);
  if (!t) throw std::invalid_argument("no table '" + path + "' in the scene format");
  return *t;
}

// "(root)" names the document root in a block.
std::vector<std::string> table_paths(std::vector<std::string> args) {
  for (std::string& p : args)
    if (p == "(root)") p.clear();
  return args;
}

}  // namespace

std::string scene_keys_markdown(const std::vector<std::string>& paths) {
  std::string out = "| key | unit | default | allowed |\n|---|---|---|---|\n";
  for (const std::string& path : paths) {
    const scene_detail::SceneTable& t = table_at(path);
    for (const scene_detail::KeyDoc& k : t.docs()) {
      const std::string key = paths.size() > 1 && !path.empty() ? path + "." + k.name : k.name;
      out +=
          "| `" + key + "` | " + k.unit + " | " + cell(k.default_text) + " | " + k.allowed + " |\n";
    }
  }
  return out;
}

std::string scene_keys_reference() {
  std::string out =
      "# granbox scene keys\n\nSI units; every key is optional (docs/scene-format.md).\n";
  for (const scene_detail::SceneTable& t : scene_detail::scene_tables()) {
    if (t.keys.empty()) continue;
    out += "\n## " + (t.path.empty() ? std::string("top level") : "[" + t.path + "]") + "\n\n";
    out += scene_keys_markdown({t.path});
  }
  return out;
}

std::string regenerate_key_blocks(const std::string& text) {
  return regenerate_doc_blocks(text, "keys", [](const std::vector<std::string>& args) {
    return scene_keys_markdown(table_paths(args));
  });
}

std::vector<std::string> tables_without_block(const std::string& text) {
  std::vector<std::string> listed;
  for (const std::vector<std::string>& args : doc_block_args(text, "keys"))
    for (const std::string& p : table_paths(args)) listed.push_back(p);
  std::vector<std::string> missing;
  for (const scene_detail::SceneTable& t : scene_detail::scene_tables())
    if (!t.keys.empty() && std::find(listed.begin(), listed.end(), t.path) == listed.end())
      missing.push_back(t.path.empty() ? "(root)" : t.path);
  return missing;
}

}  // namespace granbox
