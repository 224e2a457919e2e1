#pragma once
// Running the granbox binary from the command-line tests: its path, the scene library, a
// temporary directory per test, and one call that captures the exit code and both streams.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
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

// Runs a shell command line, capturing both streams.
inline Result run_command_line(const std::string& command) {
  const fs::path dir = temp_dir("io");
  const std::string cmd = command + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  fs::remove_all(dir);
  return r;
}

// Runs granbox with args (shell-quoted by the caller where needed), capturing both streams.
inline Result granbox(const std::string& args) { return run_command_line(kGranbox + " " + args); }

// The same under `timeout`: a hang is exit code 124, never a stalled suite.
inline Result granbox_within(int seconds, const std::string& args) {
  return run_command_line("timeout " + std::to_string(seconds) + " " + kGranbox + " " + args);
}

// Writes `text` to p, making its folders.
inline void spit(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Every entry under dir (relative path -> contents; a folder "<dir>", a link "<link>"): what
// a refused command must leave as it was.
inline std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> all;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    all[fs::relative(e.path(), dir).string()] = e.is_symlink()     ? "<link>"
                                                : e.is_directory() ? "<dir>"
                                                                   : slurp(e.path());
  return all;
}

}  // namespace cli_test
