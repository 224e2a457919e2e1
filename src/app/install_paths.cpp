#include "app/install_paths.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "process/process.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

bool holds_data(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "python" / "granbox_report" / "__init__.py", ec);
}

// Whether `path` lies inside `dir` (both made absolute and normal).
bool inside(const fs::path& path, const fs::path& dir) {
  const std::string p = fs::weakly_canonical(path).string();
  const std::string d = fs::weakly_canonical(dir).string() + "/";
  return p.compare(0, d.size(), d) == 0;
}

}  // namespace

std::string granbox_data_dir() {
  if (const char* env = std::getenv("GRANBOX_DATA_DIR"); env && *env) {
    if (!holds_data(env))
      throw std::runtime_error(std::string("GRANBOX_DATA_DIR=") + env +
                               " holds no python/granbox_report/ (it is laid out like "
                               "<prefix>/share/granbox)");
    return env;
  }
  const fs::path exe = self_executable();
  const fs::path installed = (exe.parent_path() / GRANBOX_DATA_FROM_BIN).lexically_normal();
  if (holds_data(installed)) return installed.string();
  if (inside(exe, GRANBOX_BUILD_DIR) && holds_data(GRANBOX_SOURCE_DIR)) return GRANBOX_SOURCE_DIR;
  throw std::runtime_error(
      "granbox's data (python/, scripts/) is not where it is installed: " + installed.string() +
      " (reinstall granbox, or give GRANBOX_DATA_DIR=<prefix>/share/granbox)");
}

}  // namespace granbox
