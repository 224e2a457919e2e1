#pragma once
// The granbox subcommands. Each returns the process exit code:
//   0 success, 1 the run failed (runtime error), 2 bad input (nothing run, nothing written),
//   3 (compare) the engines disagree,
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

struct RenderArgs {
  std::string run_dir;  // the run whose snapshots are drawn
  std::string out_dir;  // -o DIR; default RUN_DIR/render
  double every = 0;     // --every s; 0: the scene's frames_interval (or its sample interval)
  std::string size;     // --size WIDTHxHEIGHT, px
  std::string movie;    // --movie out.mp4 (ffmpeg)
  bool follow = false;  // --follow: window following the intruders
  bool force = false;   // replace earlier frames
};

struct CompareArgs {
  SceneArgs scene;
  std::string out_dir;  // -o DIR; default runs/<scene name>-compare
  bool force = false;   // replace an earlier comparison in out_dir
  bool quiet = false;   // no progress line
  int jobs = 2;         // 2: both engines at once (dem on one thread); 1: one after the other
  int frames = 4;       // side-by-side frames over the shorter run (0: none)
};

int check_command(const SceneArgs& args);
int compare_command(const CompareArgs& args);
int run_command(const RunArgs& args);
int render_command(const RenderArgs& args);
int analyze_command(const std::string& run_dir, const std::string& out_dir, bool force);
int prepare_command(const SceneArgs& args, const std::string& packing_path, bool force);

// Reads the scene with its overrides; InputError propagates.
struct Scene;
Scene load_scene(const SceneArgs& args);

}  // namespace granbox
