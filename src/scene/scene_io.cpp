#include "scene/scene_io.h"

#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/bounded_read.h"
#include "scene/engine_catalogue.h"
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

std::string read_scene_text(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError(path, 0, "", "is a directory, not a " + what + " file");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw InputError(path, 0, "", "is not a regular file (a " + what + " file is TOML text)");
  // The one reader rule (core/bounded_read.h): a FIFO, a device or a file beyond any scene
  // is refused unread.
  const std::string text =
      read_bounded(path, "a " + what + " file", kSceneFileLimit, "a " + what + " file");
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t at = line.find_first_not_of(" \t\r\f\v");
    if (at != std::string::npos && line[at] != '#') return text;
  }
  throw InputError(path, 0, "",
                   "the " + what +
                       " file holds no keys (empty or comments only); granbox does not run its "
                       "built-in defaults from it: write the keys you mean (docs/scene-format.md)");
}

InputError locate_refusal(const InputError& e, const std::string& path,
                          const std::vector<std::string>& overrides) {
  if (e.line() > 0 || e.key().empty()) return e;
  for (const std::string& o : overrides) {
    const std::size_t eq = o.find('=');
    std::string key = o.substr(0, eq);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (eq != std::string::npos && key == e.key())
      return InputError(path, 0, e.key(), e.message() + " (given by --set)");
  }
  try {
    const toml::table root =
        toml::parse(read_bounded(path, "a scene file", kSceneFileLimit, "a scene file"), path);
    if (const toml::node* node = root.at_path(e.key()).node(); node && node->source().begin.line)
      return InputError(path, static_cast<int>(node->source().begin.line), e.key(), e.message());
  } catch (const std::exception&) {
    return e;  // the reader read it; a file changed since is refused by the next reading
  }
  return InputError(path, 0, e.key(),
                    e.message() + " (the file does not set " + e.key() + ": its default applies)");
}

std::string without_trailing_comment(const std::string& line) {
  bool in_string = false;
  std::size_t end = line.size();
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (in_string && c == '\\') {
      ++k;  // an escaped character, \" included
    } else if (c == '"') {
      in_string = !in_string;
    } else if (c == '#' && !in_string) {
      end = k;
      break;
    }
  }
  while (end > 0 && (line[end - 1] == ' ' || line[end - 1] == '\t')) --end;
  return line.substr(0, end);
}

std::string without_comments(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.empty() || line.front() != '#')
      out.append(without_trailing_comment(line)).append("\n");
  return out;
}

Scene read_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  return read_scene_string(read_scene_text(path, "scene"), path, overrides);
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
