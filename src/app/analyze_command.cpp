// granbox analyze RUN_DIR: every measure recomputed from the run's saved snapshots, written to
// RUN_DIR/analysis (or -o DIR), never into a run's own outputs.
#include <filesystem>
#include <iostream>

#include "app/command_support.h"
#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "measure/measures.h"
#include "output/output_record.h"
#include "output/run_output.h"
#include "output/snapshot_io.h"
#include "prep/packing_prep.h"
#include "run/checkpoint.h"
#include "run/run_snapshots.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

bool is_run_directory(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::exists(dir / "scene.toml", ec);
}

// Refuses (InputError, exit 2) an analysis directory that would write into a run's own
// outputs: the run directory itself, another run directory (one holding scene.toml), or a
// directory inside a run that is one of the run's own entries (fields/, snapshots/, ...)
// rather than under its analysis/ or beside its entries under a name of its own.
void check_analysis_target(const std::string& run_dir, const std::string& out_dir) {
  const fs::path run = resolved_path(run_dir), out = resolved_path(out_dir);
  const std::string advice =
      "; analyze writes into RUN_DIR/analysis (the default) or a directory outside any run";
  if (out == run)
    throw InputError(out_dir, 0, "",
                     "is the run directory itself: analyze never writes over a run's own "
                     "outputs (summary.json, network.csv, ...)" +
                         advice);
  // The nearest run directory that holds out, out included.
  for (fs::path p = out;; p = p.parent_path()) {
    if (is_run_directory(p)) {
      if (p == out)
        throw InputError(out_dir, 0, "",
                         "is a granbox run directory (it holds scene.toml): analyze never "
                         "writes over a run's own outputs" +
                             advice);
      if (p != run)
        throw InputError(out_dir, 0, "",
                         "is inside another run, " + p.string() + ": the analysis of " +
                             run.string() +
                             " goes into its own analysis/ (the default) or a directory outside "
                             "any run");
      const fs::path rel = out.lexically_relative(p);
      auto part = rel.begin();
      const std::string first = part->string();
      if (first == "analysis") {
        ++part;
        if (part == rel.end() || !granbox_writes_entry(OutputLayout::analysis, part->string()))
          return;
        throw InputError(out_dir, 0, "",
                         "is inside the analysis of " + p.string() + " (its " + part->string() +
                             "): an analysis goes into a directory of its own" + advice);
      }
      if (granbox_writes_entry(OutputLayout::run, first))
        throw InputError(out_dir, 0, "",
                         "is inside the run " + p.string() + ", in its own " + first +
                             ": analyze never writes into a run's own outputs" + advice);
      return;
    }
    if (p == p.root_path() || p.parent_path() == p) return;
  }
}

}  // namespace

int analyze_command(const std::string& run_dir, const std::string& out_arg, bool force) {
  const std::string out_dir = out_arg.empty() ? run_dir + "/analysis" : out_arg;
  Scene scene;
  std::vector<std::string> files;
  const std::string source = resolved_path(run_dir).string();
  try {
    if (!fs::is_directory(run_dir)) throw InputError(run_dir, 0, "", "no such run directory");
    scene = read_scene_file(run_dir + "/scene.toml");
    if (list_snapshot_files(run_dir).empty())
      throw InputError(run_dir, 0, "",
                       "no snapshot files under snapshots/ (was output.contacts off?)");
    refuse_symlinked_output(out_dir);
    check_analysis_target(run_dir, out_dir);
    // Every snapshot is checked against the run, and read whole, before anything is written.
    files = checked_run_snapshots(run_dir, scene, load_packing(run_dir + "/packing.txt", scene));
    std::error_code ec;
    if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec))
      throw InputError(out_dir, 0, "", "exists and is not a directory");
    if (fs::exists(out_dir, ec) && !fs::is_empty(out_dir, ec)) {
      if (!force)
        throw InputError(out_dir, 0, "",
                         "analysis directory is not empty; pass --force to replace it");
      refuse_foreign_entries(out_dir, OutputLayout::analysis,
                             "--force replaces only what an earlier granbox analyze wrote");
      // ... of this run: another run's analysis is that run's.
      const std::optional<OutputRecord> record = read_output_record(out_dir);
      if (record && record->source != source)
        throw InputError(out_dir, 0, "",
                         "holds the analysis of another run (" + record->source +
                             "); --force replaces only an earlier analysis of " + source +
                             ": nothing was removed, choose another directory with -o");
    }
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    if (force) remove_granbox_outputs(out_dir, OutputLayout::analysis);
    fs::create_directories(out_dir);
    open_output_record(out_dir, "analyze", source);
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
    summary["source_run"] = source;  // resolved: the run this analysis is of
    summary["scene_identity"] = scene_identity_hex(scene);
    summary["snapshots_analyzed"] = files.size();
    write_file_atomic(out_dir + "/summary.json", summary.dump(2) + "\n");
    close_layout_record(out_dir, OutputLayout::analysis, source);
    std::cerr << "analyzed " << files.size() << " snapshots; outputs in " << out_dir << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace granbox
