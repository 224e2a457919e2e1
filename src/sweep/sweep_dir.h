#pragma once
// A sweep directory (docs/sweep.md): sweep.json (the manifest: series, cases, their
// values), one run directory per case (DIR/<case>/, holding the case's resolved scene.toml
// before it runs), logs/<case>.log (what the runs printed) and logs/<case>.json (attempts).
#include <string>
#include <vector>

namespace granbox {

struct Series;
struct Scene;

struct SweepDirCase {
  std::string name;  // case name = run directory name under the sweep directory
  int threads = 1;   // run.threads of the case
};

// The cases of DIR/sweep.json in order. Throws InputError when it is missing or unreadable.
std::vector<SweepDirCase> read_sweep_cases(const std::string& sweep_dir);

// The whole file (empty when it cannot be read).
std::string read_text_file(const std::string& path);

// The local pool of `granbox sweep` (sweep_local.cpp): every case of `series` not yet complete
// in `dir`, `jobs` `granbox sweep-case` processes at a time. Returns the sweep's exit code.
int run_local_sweep(const Series& series, const std::string& dir, int jobs, bool quiet);

// How far the run in run_dir is, 0 to 1, from its intruders.csv: the larger of the last
// sample time / run.duration and, where the scene stops at the far wall, the distance the
// leading intruder has covered from its first sample towards Lx - far_wall_distance.
// 0 when there is no sample yet. The sweep's progress line and ETA.
double run_progress(const std::string& run_dir, const Scene& scene);

// 'text' quoted for a POSIX shell.
std::string shell_quote(const std::string& text);

// Runs one case of a sweep directory (granbox sweep-case): nothing when it is complete
// (DONE), `granbox run --resume` when it has a checkpoint, else a fresh `granbox run` of its
// scene.toml; a failed attempt is retried once. Returns 0 complete, 1 failed, 2 bad input,
// 3 the case is being run by another process (its lock, logs/<case>.lock, is held),
// 128+signal interrupted. `index` is 1-based (Slurm array task id) when case_name is empty.
int sweep_case_command(const std::string& sweep_dir, const std::string& case_name, int index);

}  // namespace granbox
