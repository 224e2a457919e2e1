// granbox sweep SERIES: expand a series into a sweep directory (docs/sweep.md), then run its
// cases locally (sweep_local.cpp) or emit them for GNU parallel or a Slurm job array. Also the
// series side of `granbox check`.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/command_support.h"
#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/error.h"
#include "output/output_record.h"
#include "prep/packing_prep.h"
#include "process/process.h"
#include "run/checkpoint.h"
#include "scene/scene_io.h"
#include "scene/sweep.h"
#include "sweep/sweep_dir.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string read_text(const fs::path& path) { return read_text_file(path.string()); }
json value_json(const SweepValue& v) {
  try {
    switch (v.kind) {
      case SweepValue::Kind::number:
        return std::stod(v.toml);
      case SweepValue::Kind::integer:
        return std::stoll(v.toml);
      case SweepValue::Kind::boolean:
        return v.toml == "true";
      case SweepValue::Kind::string:
        return v.label;
      case SweepValue::Kind::other:
        return v.toml;
    }
  } catch (const std::exception&) {  // inf, nan: keep the TOML text
  }
  return v.toml;
}

std::string values_text(const SweepCase& c) {
  std::string text;
  for (const SweepValue& v : c.values) text += (text.empty() ? "" : ", ") + v.key + "=" + v.toml;
  return text.empty() ? "(the base scene)" : text;
}

int max_threads(const Series& series) {
  int threads = 1;
  for (const SweepCase& c : series.cases) threads = std::max(threads, c.scene.run.threads);
  return threads;
}

// An exclusive flock on the sweep directory itself (made when absent: nothing else is written
// before the checks), held while the sweep is expanded. Best effort: where the file system
// cannot lock a directory, the expansion goes on unlocked.
class ExpansionLock {
 public:
  explicit ExpansionLock(const fs::path& dir) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) fs::create_directories(dir, ec);
    fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0) return;
    while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~ExpansionLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  ExpansionLock(const ExpansionLock&) = delete;
  ExpansionLock& operator=(const ExpansionLock&) = delete;

 private:
  int fd_ = -1;
};

// True if the case's earlier scene is `now` but for a shorter run.duration.
bool only_shorter(const fs::path& scene_file, const Scene& now) {
  Scene before;
  try {
    before = read_scene_file(scene_file.string());
  } catch (const std::exception&) {
    return false;
  }
  if (!(now.run.duration > before.run.duration)) return false;
  before.run.duration = now.run.duration;
  return without_comments(write_scene_toml(before)) == without_comments(write_scene_toml(now));
}

// Writes (or checks against an earlier expansion) the sweep directory of a series. With
// --extend, a case that ran for a shorter run.duration takes the longer scene: one that
// completed by its duration loses DONE and goes on from its checkpoint (sweep-case resumes
// it); one that ended at the far wall or stalled is what the longer run gives, and stays done.
void expand_sweep(const Series& series, const SweepArgs& args, const fs::path& dir) {
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(dir.string(), 0, "", "exists and is not a directory");
  // Two sweeps started into one directory at once expand it one after the other (the second
  // finds the first's expansion, the same, and they share the cases: sweep_local.cpp).
  const ExpansionLock lock(dir);
  if (fs::exists(dir) && !fs::is_empty(dir) && !fs::exists(dir / "sweep.json"))
    throw InputError(dir.string(), 0, "",
                     "directory is not empty and holds no sweep (no sweep.json); choose another "
                     "with -o");
  // A sweep directory holds one series: another series (or this one with cases that are
  // gone) is refused, never written over its sweep.json.
  if (fs::exists(dir / "sweep.json")) {
    json before;
    try {
      before = json::parse(read_bounded((dir / "sweep.json").string(), "a sweep manifest",
                                        kJsonFileLimit, "a sweep.json"));
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError((dir / "sweep.json").string(), 0, "",
                       std::string("is not a sweep manifest granbox can read (") + e.what() +
                           "); nothing was changed: choose another -o");
    }
    const std::string name = before.value("series", std::string());
    if (name != series.name)
      throw InputError((dir / "sweep.json").string(), 0, "",
                       "this directory holds the sweep of series '" + name + "', not of '" +
                           series.name + "'; nothing was changed: choose another -o");
    std::vector<std::string> gone;
    if (before.contains("cases") && before["cases"].is_array())
      for (const json& c : before["cases"]) {
        const std::string case_name = c.value("name", std::string());
        if (std::none_of(series.cases.begin(), series.cases.end(),
                         [&](const SweepCase& k) { return k.name == case_name; }))
          gone.push_back(case_name);
      }
    if (!gone.empty()) {
      std::string list;
      for (std::size_t k = 0; k < gone.size() && k < 5; ++k) list += (k ? ", " : "") + gone[k];
      if (gone.size() > 5) list += " and " + std::to_string(gone.size() - 5) + " more";
      throw InputError((dir / "sweep.json").string(), 0, "",
                       "the sweep here has cases the series no longer has (" + list +
                           "): writing it again would drop them from the sweep and its report; "
                           "nothing was changed: choose another -o");
    }
  }
  std::vector<std::string> texts;
  std::vector<std::pair<std::size_t, std::string>> extended;  // case, why it ended
  for (std::size_t k = 0; k < series.cases.size(); ++k) {
    const SweepCase& c = series.cases[k];
    texts.push_back(write_scene_toml(c.scene));
    const fs::path run_dir = dir / c.name;
    const fs::path scene_file = run_dir / "scene.toml";
    if (!fs::exists(scene_file) ||
        without_comments(read_text(scene_file)) == without_comments(texts.back()))
      continue;
    const bool longer = only_shorter(scene_file, c.scene);
    if (!longer || !args.extend)
      throw InputError(scene_file.string(), 0, "",
                       "case '" + c.name +
                           "' ran here with a different scene (another engine, "
                           "--set or an edited series?); choose another -o, or remove " +
                           run_dir.string() + " to run it again" +
                           (longer ? " (only run.duration is longer: --extend continues the "
                                     "case from its checkpoint)"
                                   : ""));
    const bool done = fs::exists(run_dir / "DONE");
    const std::string reason = done ? run_end_reason(run_dir.string()) : "";
    if (done && reason.empty())
      throw InputError((run_dir / "summary.json").string(), 0, "end_reason",
                       "case '" + c.name +
                           "' is complete, but why it ended cannot be read: it cannot be "
                           "extended; remove " +
                           run_dir.string() + " to run it again");
    if (done && reason == "duration" && !fs::exists(run_dir / "checkpoint.bin"))
      throw InputError(run_dir.string(), 0, "",
                       "case '" + c.name +
                           "' completed by its duration without a checkpoint "
                           "(output.checkpoint_interval = 0): it cannot be extended; remove " +
                           run_dir.string() + " to run it again");
    extended.push_back({k, reason});
  }
  for (const auto& [k, reason] : extended) {
    const fs::path run_dir = dir / series.cases[k].name;
    const bool goes_on = reason.empty() || reason == "duration";  // "": not complete
    write_file_atomic((run_dir / "scene.toml").string(), texts[k]);
    if (goes_on) fs::remove(run_dir / "DONE");
    update_output_record(run_dir.string(), {"scene.toml", "DONE"});  // the sweep rewrote them
    std::cerr << "case " << series.cases[k].name
              << ": extended to run.duration = " << series.cases[k].scene.run.duration << " s"
              << (goes_on ? " (goes on from its checkpoint)"
                          : " (it ended by " + reason + ": complete as it is)")
              << "\n";
  }
  fs::create_directories(dir / "logs");
  json manifest = {{"format", "granbox-sweep 1"},
                   {"series", series.name},
                   {"source", fs::absolute(series.source_path).lexically_normal().string()},
                   {"form", series.form},
                   {"overrides", args.series.overrides},
                   {"engine", args.series.engine},
                   {"granbox", self_executable()},
                   {"cases", json::array()}};
  for (std::size_t k = 0; k < series.cases.size(); ++k) {
    const SweepCase& c = series.cases[k];
    json values = json::object();
    for (const SweepValue& v : c.values) values[v.key] = value_json(v);
    manifest["cases"].push_back({{"index", k + 1},
                                 {"name", c.name},
                                 {"values", values},
                                 {"engine", c.scene.run.engine},
                                 {"scene_identity", scene_identity_hex(c.scene)},
                                 {"threads", c.scene.run.threads},
                                 {"run_dir", c.name}});
    const fs::path scene_file = dir / c.name / "scene.toml";
    std::error_code ec;
    if (!fs::exists(scene_file) && !fs::exists(dir / c.name / "checkpoint.bin")) {
      fs::create_directories(dir / c.name);
      try {
        write_file_atomic(scene_file.string(), texts[k]);
        // The case directory is a run not yet started: its scene.toml is granbox's (the
        // record lets the case's run --force replace it, and only it).
        if (!fs::exists(dir / c.name / kOutputRecordName, ec) && fs::exists(scene_file, ec) &&
            !fs::exists(dir / c.name / "intruders.csv", ec))
          close_output_record((dir / c.name).string(), "run");
      } catch (const std::exception&) {
        // A cooperating sweep's fresh run of the case wrote its scene.toml at this moment (a
        // fresh run replaces the one there): that one is the case's.
        if (!fs::exists(scene_file)) throw;
      }
    } else if (!fs::exists(dir / c.name / kOutputRecordName, ec) &&
               std::distance(fs::directory_iterator(dir / c.name, ec), fs::directory_iterator()) ==
                   1 &&
               without_comments(read_text(scene_file)) == without_comments(texts[k])) {
      // A case expanded by a granbox before records, not started: its scene.toml is the
      // sweep's (the same text), now recorded as such.
      close_output_record((dir / c.name).string(), "run");
    }
  }
  write_file_atomic((dir / "sweep.json").string(), manifest.dump(2) + "\n");
}

// The positions in series.cases of the cases --cases names (every case without it), in
// series order. A name the series lacks is refused, with the names it has.
std::vector<std::size_t> selected_cases(const Series& series, const SweepArgs& args) {
  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < series.cases.size(); ++k)
    if (args.cases.empty() ||
        std::find(args.cases.begin(), args.cases.end(), series.cases[k].name) != args.cases.end())
      chosen.push_back(k);
  for (const std::string& name : args.cases) {
    const bool known = std::any_of(series.cases.begin(), series.cases.end(),
                                   [&](const SweepCase& c) { return c.name == name; });
    if (known) continue;
    std::string names;
    for (const SweepCase& c : series.cases) names += (names.empty() ? "" : ", ") + c.name;
    throw InputError(series.source_path, 0, "--cases",
                     "series " + series.name + " has no case '" + name + "'; allowed: " + names);
  }
  return chosen;
}

int emit_parallel(const Series& series, const std::vector<std::size_t>& chosen, const fs::path& dir,
                  int jobs) {
  std::string lines;
  const std::string self = self_executable();
  for (const std::size_t k : chosen)
    lines += shell_quote(self) + " sweep-case " + shell_quote(dir.string()) + " " +
             shell_quote(series.cases[k].name) + "\n";
  write_file_atomic((dir / "jobs.txt").string(), lines);
  std::cerr << "wrote " << (dir / "jobs.txt").string() << ": " << chosen.size()
            << " jobs, one `granbox sweep-case` per case. Run them with\n  parallel --jobs " << jobs
            << " --joblog " << shell_quote((dir / "logs" / "parallel.joblog").string())
            << " --resume < " << shell_quote((dir / "jobs.txt").string())
            << "\n(--resume-failed also reruns failed jobs; complete cases are skipped either "
               "way)\n";
  return 0;
}

int emit_slurm(const Series& series, const std::vector<std::size_t>& chosen, const SweepArgs& args,
               const fs::path& dir) {
  const int threads = max_threads(series);
  std::string script = "#!/bin/bash\n";
  script += "# granbox sweep " + series.name + ": one Slurm array task per case of " +
            (dir / "sweep.json").string() + ".\n";
  script += "# Submit: sbatch " + (dir / "sweep.sbatch").string() +
            "   (resubmitting skips complete cases, resumes interrupted ones)\n";
  script += "#SBATCH --job-name=granbox-" + series.name + "\n";
  // The array task ids are the cases' indices in sweep.json (1-based, series order).
  std::string array;
  if (chosen.size() == series.cases.size()) {
    array = "1-" + std::to_string(series.cases.size());
  } else {
    for (const std::size_t k : chosen) {
      if (!array.empty()) array += ',';
      array += std::to_string(k + 1);
    }
  }
  if (args.slurm_max_running > 0) array.append("%").append(std::to_string(args.slurm_max_running));
  script += "#SBATCH --array=" + array + "\n";
  script += "#SBATCH --ntasks=1\n";
  script += "#SBATCH --cpus-per-task=" + std::to_string(threads) + "\n";
  script += "#SBATCH --output=" + (dir / "logs" / "slurm-%A_%a.out").string() + "\n";
  if (!args.slurm_time.empty()) script += "#SBATCH --time=" + args.slurm_time + "\n";
  if (!args.slurm_partition.empty()) script += "#SBATCH --partition=" + args.slurm_partition + "\n";
  if (!args.slurm_mem.empty()) script += "#SBATCH --mem=" + args.slurm_mem + "\n";
  for (const std::string& option : args.slurm_options) script += "#SBATCH " + option + "\n";
  script += "exec " + shell_quote(self_executable()) + " sweep-case " + shell_quote(dir.string()) +
            " --index \"$SLURM_ARRAY_TASK_ID\"\n";
  const std::string path = (dir / "sweep.sbatch").string();
  write_file_atomic(path, script);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  std::cerr << "wrote " << path << ": a " << chosen.size()
            << "-task Slurm job array; submit it with\n  sbatch " << shell_quote(path) << "\n";
  return 0;
}

// The local pool: N `granbox sweep-case` processes at a time.
}  // namespace

Series load_series(const SceneArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  if (!args.engine.empty()) overrides.push_back("run.engine=\"" + args.engine + "\"");
  Series series = read_series_file(args.scene_path, overrides);
  for (const SweepCase& c : series.cases) {
    try {
      validate_packing_request(c.scene);
      if (!c.scene.prep.packing_file.empty())
        check_packing_for_scene(c.scene, load_packing(c.scene.prep.packing_file, c.scene),
                                c.scene.prep.packing_file);
    } catch (const InputError& e) {
      // At the key's line (or "given by --set"), unless the case's own sweep value sets it.
      const bool by_case = std::any_of(c.values.begin(), c.values.end(),
                                       [&](const SweepValue& v) { return v.key == e.key(); });
      const InputError at = by_case ? e : locate_in_scene(e, args);
      if (series.form == "scene") throw at;
      throw InputError(at.file(), at.line(), at.key(),
                       "case '" + c.name + "': " + at.message() +
                           (by_case ? " (the case's value in [sweep])" : ""));
    }
  }
  return series;
}

void print_series(const Series& series) {
  std::cout << "series " << series.name << " (" << series.source_path
            << "): " << series.cases.size() << " cases, form " << series.form << "\n";
  for (std::size_t k = 0; k < series.cases.size(); ++k) {
    const SweepCase& c = series.cases[k];
    std::cout << "  " << k + 1 << "  " << c.name << "  " << values_text(c) << "  [engine "
              << c.scene.run.engine << ", duration " << c.scene.run.duration << " s, seed "
              << c.scene.run.seed << "]\n";
  }
}

int sweep_command(const SweepArgs& args) {
  Series series;
  std::vector<std::size_t> chosen;
  fs::path dir;
  int jobs = args.jobs;
  const int refused = check_input([&] {
    if (!args.emit.empty() && args.emit != "parallel" && args.emit != "slurm")
      throw InputError("", 0, "", "--emit '" + args.emit + "': allowed: parallel, slurm");
    if (args.jobs < 0) throw InputError("", 0, "", "--jobs must be >= 1 (0: automatic)");
    series = load_series(args.series);
    chosen = selected_cases(series, args);
    for (const std::string& w : scene_warnings(series.cases.front().scene))
      std::cerr << "warning: " << w << "\n";
    dir = fs::absolute(args.out_dir.empty() ? "runs/" + series.name : args.out_dir)
              .lexically_normal();
    if (jobs == 0) {
      const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      jobs = std::max(1, cores / max_threads(series));
    }
    expand_sweep(series, args, dir);
  });
  if (refused != 0) return refused;
  try {
    if (args.emit == "parallel") return emit_parallel(series, chosen, dir, jobs);
    if (args.emit == "slurm") return emit_slurm(series, chosen, args, dir);
    if (chosen.size() == series.cases.size())
      return run_local_sweep(series, dir.string(), jobs, args.quiet);
    Series some = series;  // the sweep directory holds every case; these run
    some.cases.clear();
    for (const std::size_t k : chosen) some.cases.push_back(series.cases[k]);
    return run_local_sweep(some, dir.string(), jobs, args.quiet);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace granbox
