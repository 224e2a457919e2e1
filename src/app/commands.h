#pragma once
// The granbox subcommands. Each returns the process exit code:
//   0 success, 1 the run failed (runtime error), 2 bad input (nothing run, nothing written),
//   130/143 interrupted by SIGINT/SIGTERM (outputs flushed, summary written).
#include <string>
#include <vector>

namespace granbox {

struct SceneArgs {
  std::string scene_path;              // scene file
  std::vector<std::string> overrides;  // --set key=value
  std::string engine;                  // --engine NAME (same as --set run.engine="NAME")
};

struct RunArgs {
  SceneArgs scene;
  std::string out_dir;  // -o DIR; default runs/<scene name>
  bool force = false;   // replace an earlier run in out_dir
  bool quiet = false;   // no progress line
  std::string resume;   // --resume RUN_DIR: continue that run from its checkpoint
};

int check_command(const SceneArgs& args);
int run_command(const RunArgs& args);
int analyze_command(const std::string& run_dir, const std::string& out_dir, bool force);
int prepare_command(const SceneArgs& args, const std::string& packing_path, bool force);

// Reads the scene with its overrides; InputError propagates.
struct Scene;
Scene load_scene(const SceneArgs& args);

}  // namespace granbox
