// Sweep directory helpers (sweep_dir.h): the manifest's cases, this executable, shell quoting.
#include "sweep/sweep_dir.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/bounded_read.h"
#include "core/error.h"

namespace granbox {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string read_text_file(const std::string& path) {
  try {
    return read_bounded(path, "a sweep's file", kJsonFileLimit, "a sweep.json or scene.toml");
  } catch (const std::exception&) {
    return "";
  }
}

std::vector<SweepDirCase> read_sweep_cases(const std::string& sweep_dir) {
  const fs::path path = fs::path(sweep_dir) / "sweep.json";
  if (!fs::exists(path))
    throw InputError(path.string(), 0, "", "not a sweep directory (no sweep.json)");
  std::vector<SweepDirCase> cases;
  try {
    const json manifest = json::parse(
        read_bounded(path.string(), "a sweep manifest", kJsonFileLimit, "a sweep.json"));
    for (const json& c : manifest.at("cases"))
      cases.push_back({c.at("name").get<std::string>(), c.value("threads", 1)});
  } catch (const json::exception& e) {
    throw InputError(path.string(), 0, "", std::string("unreadable manifest: ") + e.what());
  }
  return cases;
}

std::string shell_quote(const std::string& text) {
  const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("/._-+=:,@", c);
  });
  if (plain) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace granbox
