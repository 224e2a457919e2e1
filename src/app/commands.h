#pragma once
// The granbox subcommands. Each returns the process exit code:
//   0 success, 1 the run failed (runtime error), 2 bad input (nothing run, nothing written),
//   3 (compare) the engines disagree,
//   130/143 interrupted by SIGINT/SIGTERM (outputs flushed, summary written).
#include <string>
#include <vector>

#include "core/error.h"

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
  double duration = 0;  // --duration T (with --resume): continue to T s; 0: the run's own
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

int compare_command(const CompareArgs& args);
struct SweepArgs {
  SceneArgs series;     // the series file, --set and --engine for every case
  std::string out_dir;  // -o DIR; default runs/<series name>
  int jobs = 0;         // --jobs N worker processes; 0: cores / run.threads
  std::string emit;     // "", "parallel" (job list) or "slurm" (array script)
  bool quiet = false;   // no progress line
  bool extend = false;  // --extend: cases run for a shorter run.duration go on from checkpoints
  std::vector<std::string> cases;  // --cases A,B: run (or emit) only these cases of the series
  std::string slurm_time;          // --slurm-time, #SBATCH --time
  std::string slurm_partition;     // --slurm-partition
  std::string slurm_mem;           // --slurm-mem, #SBATCH --mem
  int slurm_max_running = 0;       // --slurm-max-running: array %N limit; 0: none
  std::vector<std::string> slurm_options;  // --slurm-option, verbatim #SBATCH lines
};

struct ReportArgs {
  std::vector<std::string> sweep_dirs;  // sweeps (or single run directories), one table
  std::string out_dir;                  // -o DIR; default SWEEP_DIR/report
  std::string frames;                   // --frames CASE: the case whose frame strip is drawn
  std::vector<std::string> references;  // --reference DIR (repeatable): single-intruder runs or
                                        // sweeps (the drag levels)
  std::string windows;                  // --windows T0,T1,...: the mean drag in each window, s
  std::string cases;                    // --cases A,B: only these cases (names in their series)
  bool cases_given = false;             // --cases was given (an empty list is an error)
  bool force = false;                   // --force: replace an earlier report there
};

// check_case: with a series, print that case's resolved scene instead of the case list.
int check_command(const SceneArgs& args, const std::string& check_case = "");
// Prints every scene key (Markdown); with a file, regenerates that file's key tables in place.
// granbox options [--update FILE]: the numeric command-line options (app/options.h).
int options_command(const std::string& update_file);
int keys_command(const std::string& update_file);
// Prints every measured quantity (Markdown, or with json the JSON the Python report reads);
// with a file, regenerates that file's quantity tables in place.
int quantities_command(bool json, const std::string& update_file);
int sweep_command(const SweepArgs& args);
int report_command(const ReportArgs& args);
int run_command(const RunArgs& args);
int render_command(const RenderArgs& args);
int analyze_command(const std::string& run_dir, const std::string& out_dir, bool force);
int prepare_command(const SceneArgs& args, const std::string& packing_path, bool force);

// Reads the scene with its overrides; InputError propagates.
struct Scene;
Scene load_scene(const SceneArgs& args);
// A refusal of a check made after reading args' scene (line 0, a scene key, e.g. a packing
// that cannot be prepared) placed at its key's line or "(given by --set)" (locate_refusal).
InputError locate_in_scene(const InputError& e, const SceneArgs& args);
// Reads a series (a scene with or without [sweep]) and checks every case's packing request.
struct Series;
Series load_series(const SceneArgs& args);
void print_series(const Series& series);  // the case list, on stdout

}  // namespace granbox
