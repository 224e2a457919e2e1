// granbox report SWEEP_DIR: hands the sweep directory to the Python package
// python/granbox_report (tables, plots; docs/sweep.md) run by Debian's /usr/bin/python3,
// found beside the installed binary or in the source tree (install_paths.h).
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/command_support.h"
#include "app/commands.h"
#include "app/install_paths.h"
#include "core/error.h"
#include "output/output_record.h"
#include "output/run_output.h"
#include "process/process.h"

namespace granbox {

int report_command(const ReportArgs& args) {
  namespace fs = std::filesystem;
  for (const std::string& d : args.sweep_dirs) {
    const fs::path dir(d);
    if (!fs::is_directory(dir) ||
        (!fs::exists(dir / "sweep.json") && !fs::exists(dir / "scene.toml"))) {
      std::cerr << "error: " << d
                << ": not a sweep directory (no sweep.json) nor a run directory (no scene.toml)\n";
      return 2;
    }
  }
  // The report directory is the report's own: empty, or an earlier report's (its record) with
  // --force; never through a symbolic link.
  const std::string out = args.out_dir.empty() ? args.sweep_dirs.front() + "/report" : args.out_dir;
  try {
    refuse_symlinked_output(out);
    std::error_code ec;
    if (fs::exists(out, ec) && !fs::is_directory(out, ec))
      throw InputError(out, 0, "", "exists and is not a directory");
    if (fs::exists(out, ec) && !fs::is_empty(out, ec)) {
      if (!args.force)
        throw InputError(out, 0, "",
                         "report directory is not empty; pass --force to replace an earlier "
                         "report there, or choose another with -o");
      refuse_foreign_entries(out, OutputLayout::report,
                             "--force replaces only what an earlier granbox report wrote");
    }
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const char* python_env = std::getenv("GRANBOX_PYTHON");
  const std::string python = python_env && *python_env ? python_env : "/usr/bin/python3";
  if (access(python.c_str(), X_OK) != 0) {
    std::cerr << "error: granbox report needs Python 3 at " << python
              << " (Debian: apt-get install python3; another: GRANBOX_PYTHON=...)\n";
    return 1;
  }
  const char* package_env = std::getenv("GRANBOX_PYTHON_DIR");
  std::string package;
  try {
    package = package_env && *package_env ? package_env : granbox_data_dir() + "/python";
  } catch (const std::exception& e) {
    std::cerr << "error: granbox report: " << e.what() << "\n";
    return 1;
  }
  const char* old_path = std::getenv("PYTHONPATH");
  std::string python_path = package;
  if (old_path && *old_path) python_path.append(":").append(old_path);
  setenv("PYTHONPATH", python_path.c_str(), 1);

  std::vector<std::string> argv = {python, "-m", "granbox_report", "--granbox", self_executable()};
  argv.insert(argv.end(), {"-o", out});
  if (!args.frames.empty()) argv.insert(argv.end(), {"--frames", args.frames});
  for (const std::string& r : args.references) argv.insert(argv.end(), {"--reference", r});
  if (!args.windows.empty()) argv.insert(argv.end(), {"--windows", args.windows});
  if (args.cases_given) argv.insert(argv.end(), {"--cases", args.cases});
  argv.push_back("--");
  argv.insert(argv.end(), args.sweep_dirs.begin(), args.sweep_dirs.end());
  try {
    if (args.force) remove_granbox_outputs(out, OutputLayout::report);
    const int code = wait_child(spawn(python, argv));
    std::error_code ec;
    if (code != 2 && fs::is_directory(out, ec)) close_layout_record(out, OutputLayout::report);
    return code;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace granbox
