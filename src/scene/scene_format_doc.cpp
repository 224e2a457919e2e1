#include "scene/scene_format_doc.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "scene/key_table.h"

namespace granbox {
namespace {

constexpr std::string_view kOpen = "<!-- keys:";
constexpr std::string_view kClose = "<!-- /keys -->";

std::string cell(const std::string& text) {
  const bool code = !text.empty() && (text.front() == '"' || text.front() == '[');
  return code ? "`" + text + "`" : text;
}

const scene_detail::SceneTable& table_at(const std::string& path) {
  const scene_detail::SceneTable* t = scene_detail::find_scene_table(path);
  if (!t) throw std::invalid_argument("no table '" + path + "' in the scene format");
  return *t;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The paths a block's opening line names ("<!-- keys: run run.box2d -->").
std::vector<std::string> block_paths(const std::string& line) {
  const std::size_t end = line.rfind("-->");
  std::vector<std::string> paths = words(
      line.substr(kOpen.size(), end == std::string::npos ? std::string::npos : end - kOpen.size()));
  for (std::string& p : paths)
    if (p == "(root)") p.clear();
  return paths;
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
  std::istringstream in(text);
  std::string out, line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    out += line + "\n";
    if (line.rfind(kOpen, 0) != 0) continue;
    const int opened = number;
    std::vector<std::string> paths;
    try {
      paths = block_paths(line);
      if (paths.empty()) throw std::invalid_argument("names no table");
      out += scene_keys_markdown(paths);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("line " + std::to_string(opened) + ": " + e.what());
    }
    bool closed = false;
    while (std::getline(in, line)) {
      ++number;
      if (line == kClose) {
        closed = true;
        break;
      }
    }
    if (!closed)
      throw std::invalid_argument("line " + std::to_string(opened) + ": the block is not closed (" +
                                  std::string(kClose) + ")");
    out += std::string(kClose) + "\n";
  }
  return out;
}

std::vector<std::string> tables_without_block(const std::string& text) {
  std::vector<std::string> listed;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(kOpen, 0) == 0)
      for (const std::string& p : block_paths(line)) listed.push_back(p);
  std::vector<std::string> missing;
  for (const scene_detail::SceneTable& t : scene_detail::scene_tables())
    if (!t.keys.empty() && std::find(listed.begin(), listed.end(), t.path) == listed.end())
      missing.push_back(t.path.empty() ? "(root)" : t.path);
  return missing;
}

}  // namespace granbox
