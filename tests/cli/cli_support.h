#pragma once
// Running the granbox binary from the command-line tests: its path, the scene library, a
// temporary directory per test, and one call that captures the exit code and both streams.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cli_test {

namespace fs = std::filesystem;

inline const std::string kGranbox = std::string(GRANBOX_BINARY_DIR) + "/src/app/granbox";
inline const std::string kScenes = std::string(GRANBOX_SOURCE_DIR) + "/scenes";

struct Result {
  int exit_code = -1;
  std::string err;  // stderr
  std::string out;  // stdout
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("granbox_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs granbox with args (shell-quoted by the caller where needed), capturing both streams.
inline Result granbox(const std::string& args) {
  const fs::path dir = temp_dir("io");
  const std::string cmd =
      kGranbox + " " + args + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  fs::remove_all(dir);
  return r;
}

}  // namespace cli_test
