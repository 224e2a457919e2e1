// The layers of ARCHITECTURE.md, read from the sources: core depends on nothing of ours;
// measure, output and render on core only (helpers they share live in core); prep and the
// scene format on core; the engines on core and the scene format (their key tables); the roles
// under the command line (run, sweep, compare, process) never on app.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

// Every `#include "dir/..."` of the files under `folder` whose dir (or, for a header named in
// allowed_headers, whose whole path) is not allowed.
std::vector<std::string> foreign_includes(const std::string& folder,
                                          const std::set<std::string>& allowed_dirs,
                                          const std::set<std::string>& allowed_headers = {}) {
  const std::string prefix = "#include \"";
  std::vector<std::string> found;
  const fs::path root = fs::path(GRANBOX_SOURCE_DIR) / folder;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind(prefix, 0) != 0) continue;
      const std::string header =
          line.substr(prefix.size(), line.find('"', prefix.size()) - prefix.size());
      const std::size_t slash = header.find('/');
      if (slash == std::string::npos) continue;  // a header beside the file
      const std::string dir = header.substr(0, slash);
      if (allowed_dirs.count(dir) || allowed_headers.count(header)) continue;
      found.push_back(fs::relative(entry.path(), GRANBOX_SOURCE_DIR).string() + ": " + header);
    }
  }
  return found;
}

void expect_none(const std::vector<std::string>& found) {
  for (const std::string& f : found) ADD_FAILURE() << "layer crossed: " << f;
}

TEST(Layering, CoreDependsOnNothingElse) { expect_none(foreign_includes("src/core", {"core"})); }

TEST(Layering, MeasureOutputAndRenderDependOnCoreOnly) {
  expect_none(foreign_includes("src/measure", {"core", "measure"}));
  expect_none(foreign_includes("src/output", {"core", "output"}));
  expect_none(foreign_includes("render", {"core", "render"}));
}

// The scene format names no engine: the engines register their rows and key tables with it
// (scene/engine_catalogue.h) and so sit above it.
TEST(Layering, PrepAndSceneDependOnCoreOnly) {
  expect_none(foreign_includes("src/prep", {"core", "prep"}));
  expect_none(foreign_includes("src/scene", {"core", "scene"}));
}

TEST(Layering, EnginesDependOnCoreAndTheSceneFormatOnly) {
  expect_none(foreign_includes("src/engines", {"core", "scene", "engines"}));
}

// The roles under the command line (src/app) never reach up into it, nor into each other
// except a sweep starting processes: one run, the sweep, the comparison, the processes.
TEST(Layering, TheRolesUnderTheCommandLineDoNotReachUp) {
  expect_none(foreign_includes("src/process", {"core", "process"}));
  expect_none(foreign_includes("src/compare", {"core", "measure", "compare"}));
  expect_none(foreign_includes("src/sweep", {"core", "scene", "process", "sweep"}));
  expect_none(foreign_includes(
      "src/run", {"core", "scene", "prep", "engines", "measure", "output", "render", "run"}));
}

TEST(Layering, TheCheckSeesAForeignInclude) {  // the scan itself works
  EXPECT_FALSE(foreign_includes("src/app", {"core", "app"}).empty());
}

}  // namespace
