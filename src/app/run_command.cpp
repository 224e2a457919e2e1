// granbox run: scene -> packing -> engine steps -> samples -> outputs (see ARCHITECTURE.md).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/command_support.h"
#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_text.h"
#include "engines/engine.h"
#include "output/output_record.h"
#include "output/run_output.h"
#include "output/snapshot_files.h"
#include "output/snapshot_io.h"
#include "prep/packing_prep.h"
#include "process/process.h"
#include "run/resumable_csv.h"
#include "run/run_loop.h"
#include "run/run_snapshots.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

std::string default_out_dir(const Scene& scene) { return "runs/" + scene.name; }

// Prepares the scene's packing (a scene without prep.packing_file); saved in the run dir.
Packing obtain_packing(const Scene& scene, bool quiet) {
  std::function<void(double)> progress;
  if (!quiet)
    progress = [](double f) { std::fprintf(stderr, "\rpreparing packing: %3.0f%%", 100.0 * f); };
  try {
    Packing packing = prepare_packing(scene, progress);
    if (!quiet) std::fprintf(stderr, "\n");
    return packing;
  } catch (...) {
    if (!quiet) std::fprintf(stderr, "\n");  // the error starts its own line
    throw;
  }
}

// The run directory's checkpoint must be whole and undamaged, and continue this scene (the
// run directory's scene.toml, with --duration applied) on this packing: refused otherwise,
// naming what differs, before anything in the directory changes.
void verify_checkpoint(const std::string& dir, const Scene& scene, const Packing& packing) {
  const std::string path = dir + "/checkpoint.bin";
  RunLoopState saved;
  std::string engine_state;
  const std::string bytes = read_checkpoint_file(path, scene, packing);  // InputError: refused
  try {
    decode_checkpoint(bytes, path, saved, engine_state);
  } catch (const std::exception& e) {
    throw InputError(path, 0, "", std::string(e.what()) + "; the run cannot be resumed from it");
  }
  const std::string why =
      checkpoint_identity_mismatch(saved.identity, run_identity(scene, packing));
  if (!why.empty())
    throw InputError(dir + "/scene.toml", 0, "",
                     "checkpoint.bin does not continue this run: " + why +
                         "; put back the scene.toml and packing.txt it was written with, or "
                         "start a new run");
  // The files the checkpoint continues must be as it left them.
  for (const ObserverState& o : saved.observers) {
    std::string why;
    if (o.name == "intruders_csv") why = ResumableCsv::check_saved(dir + "/intruders.csv", o.bytes);
    if (o.name == "engine_csv") why = ResumableCsv::check_saved(dir + "/engine.csv", o.bytes);
    if (o.name == "snapshot_files") why = SnapshotFiles::check_saved(dir, o.bytes);
    if (!why.empty()) throw InputError(dir, 0, "", why + "; the run cannot be resumed");
  }
  // The measures of a resumed run are rebuilt from the saved snapshots: each must be the
  // run's own, whole and in order.
  (void)checked_run_snapshots(dir, scene, packing);
  if (scene.run.duration < saved.time)
    throw InputError(dir + "/scene.toml", 0, "run.duration",
                     "run.duration = " + format_plain(scene.run.duration) +
                         " s is shorter than the time the checkpoint reached (" +
                         format_plain(saved.time) + " s)");
}

}  // namespace

namespace {

// granbox run --resume RUN_DIR [--duration T]: the run's own scene, packing and checkpoint;
// with --duration, the scene's run.duration becomes T (longer only) before it goes on.
int resume_command(const RunArgs& args) {
  namespace fs = std::filesystem;
  const std::string dir = args.resume;
  const bool extend = args.duration != 0;
  Scene scene;
  Packing packing;
  RunDirectoryLock lock;
  try {
    if (!args.scene.scene_path.empty() || !args.scene.overrides.empty() ||
        !args.scene.engine.empty() || !args.out_dir.empty())
      throw InputError(dir, 0, "",
                       "--resume continues a run as it was: give no scene, --set, --engine or -o "
                       "(--duration T runs it for longer)");
    if (!fs::is_directory(dir)) throw InputError(dir, 0, "", "no such run directory");
    lock = RunDirectoryLock(dir);  // no other granbox process writes it while this one runs
    const bool done = fs::exists(fs::path(dir) / "DONE");
    if (done && !extend)
      throw InputError(dir, 0, "",
                       "this run is already completed (DONE exists); to run it for longer: "
                       "granbox run --resume " +
                           dir + " --duration T");
    if (done) {
      // Only a run that stopped because its time was up can go on; the far wall, a stall or
      // a failure is where it ended.
      const std::string summary_path = dir + "/summary.json";
      const std::string reason = run_end_reason(dir);
      if (reason.empty())
        throw InputError(summary_path, 0, "end_reason", "cannot read why the run ended");
      if (reason != "duration")
        throw InputError(
            summary_path, 0, "end_reason",
            "the run ended by '" + reason + "', not by its duration: there is nothing to continue");
    }
    if (!fs::exists(fs::path(dir) / "checkpoint.bin"))
      throw InputError(dir, 0, "",
                       "no checkpoint.bin to resume from (output.checkpoint_interval = 0 writes "
                       "one only on SIGINT/SIGTERM)");
    const std::string scene_path = dir + "/scene.toml";
    scene = read_scene_file(scene_path);
    if (extend) {
      if (!(args.duration > scene.run.duration) || !std::isfinite(args.duration))
        throw InputError(scene_path, 0, "run.duration",
                         "--duration " + format_plain(args.duration) +
                             " must be longer than the run's run.duration = " +
                             format_plain(scene.run.duration) +
                             " s (a resume cannot shorten a run)");
      scene = read_scene_file(scene_path, {"run.duration=" + format_plain(args.duration)});
    }
    packing = load_packing(dir + "/packing.txt", scene);
    verify_checkpoint(dir, scene, packing);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {  // what the resume writes is the run's (its record open again until the end)
    open_output_record(dir, "run");
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  if (extend) {
    // The run directory now describes the longer run; it is complete again when it ends.
    write_file_atomic(dir + "/scene.toml", write_scene_toml(scene));
    std::filesystem::remove(std::filesystem::path(dir) / "DONE");
  }
  catch_stop_signals();
  try {
    RunLoop loop(scene, packing, dir, args.quiet, &stop_signal());
    loop.resume_from_checkpoint();
    const RunOutcome outcome = loop.run();
    close_layout_record(dir, OutputLayout::run);
    // A failure is always reported; --quiet only drops the progress and completion lines.
    if (!args.quiet || outcome.status == "failed") std::cerr << outcome.message << "\n";
    return outcome.exit_code;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int run_command(const RunArgs& args) {
  if (!args.resume.empty()) return resume_command(args);
  if (args.duration != 0) {
    std::cerr << "error: --duration goes with --resume RUN_DIR; a new run takes "
                 "--set run.duration=T\n";
    return 2;
  }
  if (args.scene.scene_path.empty()) {
    std::cerr << "error: run needs a scene file (or --resume RUN_DIR)\n";
    return 2;
  }
  Scene scene;
  Packing packing;
  std::string out_dir;
  RunDirectoryLock lock;
  // Everything that can be bad input is checked before the output directory is touched.
  const int refused = check_input([&] {
    scene = load_scene(args.scene);
    out_dir = args.out_dir.empty() ? default_out_dir(scene) : args.out_dir;
    check_run_directory(out_dir, args.force);
    for (const std::string& w : scene_warnings(scene)) std::cerr << "warning: " << w << "\n";
    if (!scene.prep.packing_file.empty()) {
      packing = load_packing(scene.prep.packing_file, scene);
      check_packing_for_scene(scene, packing, scene.prep.packing_file);
    } else {
      try {
        packing = obtain_packing(scene, args.quiet);  // may refuse (grains jam): nothing written
      } catch (const InputError& e) {
        throw locate_in_scene(e, args.scene);
      }
    }
    lock = prepare_run_directory(out_dir, args.force);  // held while this process writes
  });
  if (refused != 0) return refused;

  catch_stop_signals();
  try {
    write_file_atomic(out_dir + "/scene.toml", write_scene_toml(scene));
    save_packing(packing, out_dir + "/packing.txt");
    RunLoop loop(scene, packing, out_dir, args.quiet, &stop_signal());
    const RunOutcome outcome = loop.run();
    close_layout_record(out_dir, OutputLayout::run);
    // A failure is always reported; --quiet only drops the progress and completion lines.
    if (!args.quiet || outcome.status == "failed") std::cerr << outcome.message << "\n";
    return outcome.exit_code;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace granbox
