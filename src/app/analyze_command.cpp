// granbox analyze RUN_DIR: every measure recomputed from the run's saved snapshots.
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "measure/measures.h"
#include "output/snapshot_io.h"
#include "scene/scene_io.h"

namespace granbox {

int analyze_command(const std::string& run_dir, const std::string& out_arg, bool force) {
  namespace fs = std::filesystem;
  const std::string out_dir = out_arg.empty() ? run_dir + "/analysis" : out_arg;
  Scene scene;
  std::vector<std::string> files;
  try {
    if (!fs::is_directory(run_dir)) throw InputError(run_dir, 0, "", "no such run directory");
    scene = read_scene_file(run_dir + "/scene.toml");
    files = list_snapshot_files(run_dir);
    if (files.empty())
      throw InputError(run_dir, 0, "",
                       "no snapshot files under snapshots/ (was output.contacts off?)");
    if (fs::exists(out_dir) && !fs::is_empty(out_dir) && !force)
      throw InputError(out_dir, 0, "",
                       "analysis directory is not empty; pass --force to replace it");
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    fs::create_directories(out_dir);
    std::size_t next = 0;
    nlohmann::json summary = analyze_snapshots(
        scene,
        [&](Snapshot& s) {
          if (next == files.size()) return false;
          s = read_snapshot_file(files[next++]);
          return true;
        },
        out_dir);
    summary["run_dir"] = run_dir;
    summary["snapshots_analyzed"] = files.size();
    write_file_atomic(out_dir + "/summary.json", summary.dump(2) + "\n");
    std::cerr << "analyzed " << files.size() << " snapshots; outputs in " << out_dir << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace granbox
