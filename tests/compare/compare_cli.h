#pragma once
// Runs `granbox compare` from a test: shared by the compare tests of this folder.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace granbox_compare_test {

namespace fs = std::filesystem;

inline const std::string kGranbox = std::string(GRANBOX_BINARY_DIR) + "/src/app/granbox";
inline const std::string kHere = std::string(GRANBOX_SOURCE_DIR) + "/tests/compare";

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs granbox compare on a scene and returns compare.json, with the printed table under
// "__table" and the output directory under "__dir".
inline nlohmann::json compare(const std::string& scene, const std::string& extra, int& exit_code) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("granbox_compare_" + fs::path(scene).stem().string() + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string cmd = kGranbox + " compare " + scene + " " + extra + " --frames 1 --quiet -o " +
                          dir.string() + " > " + dir.string() + ".out 2>&1";
  const int status = std::system(cmd.c_str());
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  nlohmann::json j;
  std::ifstream in(dir / "compare.json");
  if (in) j = nlohmann::json::parse(in);
  j["__table"] = slurp(dir.string() + ".out");
  j["__dir"] = dir.string();
  return j;
}

}  // namespace granbox_compare_test
