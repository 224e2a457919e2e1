// granbox command line: check, prepare, run (and, as they land, analyze, render).
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.h"
#include "app/options.h"
#include "core/version.h"
#include "sweep/sweep_dir.h"

namespace {

void add_scene_options(CLI::App* command, granbox::SceneArgs& args, bool required = true) {
  command->add_option("scene", args.scene_path, "scene file (TOML)")->required(required);
  command->add_option("--set", args.overrides,
                      "override a scene key, e.g. --set grains.packing_fraction=0.72 "
                      "(TOML value; repeatable)");
  command->add_option("--engine", args.engine, "engine: box2d or dem (overrides run.engine)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"granbox: dense 2D granular media with driven intruders"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("granbox ") + granbox::granbox_version());

  granbox::SceneArgs check_args;
  std::string check_case;
  CLI::App* check = app.add_subcommand(
      "check", "validate a scene and print it fully resolved, or a series and list its cases");
  add_scene_options(check, check_args);
  check->add_option("--case", check_case, "with a series: print this case's resolved scene");

  std::string keys_update;
  CLI::App* keys = app.add_subcommand(
      "keys", "print every scene key with its unit, default and allowed values (Markdown)");
  keys->add_option("--update", keys_update,
                   "regenerate the key tables of this Markdown file in place (the blocks "
                   "between <!-- keys: PATH --> and <!-- /keys -->, e.g. docs/scene-format.md)");

  bool quantities_json = false;
  std::string quantities_update;
  CLI::App* quantities = app.add_subcommand(
      "quantities", "print every measured quantity with its CSV column, summary entry and unit");
  quantities->add_flag("--json", quantities_json,
                       "as JSON (python/granbox_report/quantities.json, which the report reads)");
  quantities->add_option("--update", quantities_update,
                         "regenerate the quantity tables of this Markdown file in place (blocks "
                         "<!-- quantities: GROUP --> ... <!-- /quantities -->, e.g. "
                         "docs/measurements.md)");

  std::string options_update;
  CLI::App* options = app.add_subcommand(
      "options", "print every numeric command-line option with its type and range (Markdown)");
  options->add_option("--update", options_update,
                      "regenerate the option tables of this Markdown file in place (blocks "
                      "<!-- options: VERB... --> ... <!-- /options -->, e.g. "
                      "docs/command-line.md)");

  granbox::RunArgs run_args;
  CLI::App* run = app.add_subcommand("run", "run a scene, writing outputs to a directory");
  add_scene_options(run, run_args.scene, false);
  run->add_option("--resume", run_args.resume,
                  "continue the run in RUN_DIR from its last checkpoint (no scene, no --set)");
  granbox::add_checked_option(run, "run", "--duration", run_args.duration);
  run->add_option("-o,--output", run_args.out_dir, "output directory (default runs/<scene name>)");
  run->add_flag("--force", run_args.force,
                "replace what an earlier granbox run wrote in the directory (refused, "
                "nothing removed, if it holds anything else)");
  run->add_flag("-q,--quiet", run_args.quiet, "no progress line");

  granbox::CompareArgs compare_args;
  CLI::App* compare = app.add_subcommand(
      "compare",
      "run a scene on box2d and on dem from one packing and compare them (exit 0 agree, 3 "
      "disagree; tolerances: the scene's [compare] table or --set compare.KEY=VALUE)");
  add_scene_options(compare, compare_args.scene);
  compare->add_option("-o,--output", compare_args.out_dir,
                      "output directory (default runs/<scene name>-compare)");
  compare->add_flag("--force", compare_args.force,
                    "replace an earlier comparison there (only what granbox wrote)");
  compare->add_flag("-q,--quiet", compare_args.quiet, "no progress line");
  granbox::add_checked_option(compare, "compare", "--jobs", compare_args.jobs);
  granbox::add_checked_option(compare, "compare", "--frames", compare_args.frames);

  granbox::SceneArgs prepare_args;
  std::string packing_path;
  bool prepare_force = false;
  CLI::App* prepare = app.add_subcommand("prepare", "prepare a packing and save it for reuse");
  add_scene_options(prepare, prepare_args);
  prepare->add_option("-o,--output", packing_path, "packing file to write")->required();
  prepare->add_flag("--force", prepare_force, "overwrite an existing packing file");

  std::string analyze_dir, analyze_out;
  bool analyze_force = false;
  CLI::App* analyze =
      app.add_subcommand("analyze", "recompute every measure from a run's saved snapshots");
  analyze->add_option("run_dir", analyze_dir, "run directory")->required();
  analyze->add_option("-o,--output", analyze_out,
                      "output directory (default RUN_DIR/analysis; never the run directory, "
                      "another run or a run's own folders)");
  analyze->add_flag("--force", analyze_force,
                    "replace what an earlier analysis wrote there (refused if the directory "
                    "holds anything else)");

  granbox::RenderArgs render_args;
  CLI::App* render = app.add_subcommand("render", "draw movie frames from a run's snapshots");
  render->add_option("run_dir", render_args.run_dir, "run directory")->required();
  render->add_option("-o,--output", render_args.out_dir,
                     "frame directory (default RUN_DIR/render)");
  granbox::add_checked_option(render, "render", "--every", render_args.every);
  render->add_option("--size", render_args.size, "frame size WIDTHxHEIGHT, e.g. 1920x1080");
  render->add_option("--movie", render_args.movie, "also encode an H.264 movie (needs ffmpeg)");
  render->add_flag("--follow", render_args.follow, "a window that follows the intruders");
  render->add_flag("--force", render_args.force,
                   "replace an earlier render's frames (only those) and the movie file");

  granbox::SweepArgs sweep_args;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "run every case of a series (a scene with [sweep]) in a sweep directory");
  add_scene_options(sweep, sweep_args.series);
  sweep->add_option("-o,--output", sweep_args.out_dir,
                    "sweep directory (default runs/<series name>)");
  granbox::add_checked_option(sweep, "sweep", "-j,--jobs", sweep_args.jobs);
  sweep->add_option("--emit", sweep_args.emit,
                    "run nothing; write a GNU parallel job list (parallel) or a Slurm "
                    "job-array script (slurm)");
  sweep->add_flag("-q,--quiet", sweep_args.quiet, "no progress line");
  sweep->add_flag("--extend", sweep_args.extend,
                  "cases that ran here with a shorter run.duration (and otherwise the same "
                  "scene) go on from their checkpoints to the new one");
  sweep
      ->add_option("--cases", sweep_args.cases,
                   "run (or emit) only these cases of the series, by name, comma-separated; "
                   "the sweep directory still holds every case")
      ->delimiter(',');
  sweep->add_option("--slurm-time", sweep_args.slurm_time, "--emit slurm: time per task");
  sweep->add_option("--slurm-partition", sweep_args.slurm_partition, "--emit slurm: partition");
  sweep->add_option("--slurm-mem", sweep_args.slurm_mem, "--emit slurm: memory per task");
  granbox::add_checked_option(sweep, "sweep", "--slurm-max-running", sweep_args.slurm_max_running);
  sweep->add_option("--slurm-option", sweep_args.slurm_options,
                    "--emit slurm: an extra #SBATCH option, verbatim (repeatable)");

  std::string case_dir, case_name;
  int case_index = 0;
  CLI::App* sweep_case = app.add_subcommand(
      "sweep-case", "run one case of a sweep directory (skip if complete, resume, retry once)");
  sweep_case->add_option("sweep_dir", case_dir, "sweep directory")->required();
  sweep_case->add_option("case", case_name, "case name");
  granbox::add_checked_option(sweep_case, "sweep-case", "--index", case_index);

  granbox::ReportArgs report_args;
  CLI::App* report = app.add_subcommand(
      "report", "tables (CSV, Markdown) and plots (PNG) of every case of a sweep directory");
  report
      ->add_option("sweep_dirs", report_args.sweep_dirs,
                   "sweep directories (several: one table and plots over all their cases)")
      ->required();
  report->add_option("-o,--output", report_args.out_dir,
                     "report directory (default "
                     "SWEEP_DIR/report)");
  report->add_option("--frames", report_args.frames,
                     "case whose frame strip is drawn (default: the first complete case)");
  report
      ->add_option("--reference", report_args.references,
                   "run or sweep directory of the single-intruder reference (drag level; "
                   "repeatable: one level per engine)")
      ->allow_extra_args(false);  // one directory per --reference: the sweep dirs stay positional
  report->add_option("--windows", report_args.windows,
                     "edges of time windows in s, comma-separated (e.g. 5,20,30,60,100): a "
                     "table of every case's mean drag in each (windows.csv)");
  report->add_flag("--force", report_args.force,
                   "replace what an earlier granbox report wrote in the report directory "
                   "(refused, nothing removed, if it holds anything else)");
  CLI::Option* report_cases =
      report->add_option("--cases", report_args.cases,
                         "only these cases, comma-separated names within their series (e.g. "
                         "gap_0.5,gap_1.5; the report of a sweep run with sweep --cases); an "
                         "unknown name is an error that lists the names");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (*check) return granbox::check_command(check_args, check_case);
  if (*keys) return granbox::keys_command(keys_update);
  if (*options) return granbox::options_command(options_update);
  if (*quantities) return granbox::quantities_command(quantities_json, quantities_update);
  if (*sweep) return granbox::sweep_command(sweep_args);
  if (*report) {
    report_args.cases_given = report_cases->count() > 0;
    return granbox::report_command(report_args);
  }
  if (*sweep_case) {
    if (case_name.empty() == (case_index == 0)) {
      std::cerr << "error: sweep-case needs a case name or --index K, not both\n";
      return 2;
    }
    return granbox::sweep_case_command(case_dir, case_name, case_index);
  }
  if (*run) return granbox::run_command(run_args);
  if (*compare) {
    if (!compare_args.scene.engine.empty()) {
      std::cerr << "error: compare runs both engines; --engine is not an option here\n";
      return 2;
    }
    return granbox::compare_command(compare_args);
  }
  if (*render) return granbox::render_command(render_args);
  if (*analyze) return granbox::analyze_command(analyze_dir, analyze_out, analyze_force);
  if (*prepare) return granbox::prepare_command(prepare_args, packing_path, prepare_force);
  return 2;
}
