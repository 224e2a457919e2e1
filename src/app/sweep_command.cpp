// granbox sweep SERIES: expand a series into a sweep directory (docs/sweep.md) and run its
// cases with N worker processes (each one `granbox sweep-case`), or emit them for GNU
// parallel or a Slurm job array. Also the series side of `granbox check`.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/commands.h"
#include "app/sweep_dir.h"
#include "core/error.h"
#include "output/atomic_file.h"
#include "prep/packing_prep.h"
#include "scene/scene_io.h"
#include "scene/sweep.h"

extern char** environ;

namespace granbox {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::atomic<int> g_sweep_signal{0};
void on_sweep_signal(int sig) { g_sweep_signal.store(sig); }

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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

// A resolved scene without its comment lines (they name the file it was read from).
std::string without_comments(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.empty() || line.front() != '#') out.append(line).append("\n");
  return out;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

int max_threads(const Series& series) {
  int threads = 1;
  for (const SweepCase& c : series.cases) threads = std::max(threads, c.scene.run.threads);
  return threads;
}

// Writes (or checks against an earlier expansion) the sweep directory of a series.
void expand_sweep(const Series& series, const SweepArgs& args, const fs::path& dir) {
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(dir.string(), 0, "", "exists and is not a directory");
  if (fs::exists(dir) && !fs::is_empty(dir) && !fs::exists(dir / "sweep.json"))
    throw InputError(dir.string(), 0, "",
                     "directory is not empty and holds no sweep (no sweep.json); choose another "
                     "with -o");
  std::vector<std::string> texts;
  for (const SweepCase& c : series.cases) {
    texts.push_back(write_scene_toml(c.scene));
    const fs::path scene_file = dir / c.name / "scene.toml";
    if (fs::exists(scene_file) &&
        without_comments(read_text(scene_file)) != without_comments(texts.back()))
      throw InputError(scene_file.string(), 0, "",
                       "case '" + c.name +
                           "' ran here with a different scene (another engine, "
                           "--set or an edited series?); choose another -o, or remove " +
                           (dir / c.name).string() + " to run it again");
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
                                 {"threads", c.scene.run.threads},
                                 {"run_dir", c.name}});
    const fs::path scene_file = dir / c.name / "scene.toml";
    if (!fs::exists(scene_file) && !fs::exists(dir / c.name / "checkpoint.bin")) {
      fs::create_directories(dir / c.name);
      write_file_atomic(scene_file.string(), texts[k]);
    }
  }
  write_file_atomic((dir / "sweep.json").string(), manifest.dump(2) + "\n");
}

int emit_parallel(const Series& series, const SweepArgs& args, const fs::path& dir, int jobs) {
  std::string lines;
  const std::string self = self_executable();
  for (const SweepCase& c : series.cases)
    lines += shell_quote(self) + " sweep-case " + shell_quote(dir.string()) + " " +
             shell_quote(c.name) + "\n";
  write_file_atomic((dir / "jobs.txt").string(), lines);
  std::cerr << "wrote " << (dir / "jobs.txt").string() << ": " << series.cases.size()
            << " jobs, one `granbox sweep-case` per case. Run them with\n  parallel --jobs " << jobs
            << " --joblog " << shell_quote((dir / "logs" / "parallel.joblog").string())
            << " --resume < " << shell_quote((dir / "jobs.txt").string())
            << "\n(--resume-failed also reruns failed jobs; complete cases are skipped either "
               "way)\n";
  (void)args;
  return 0;
}

int emit_slurm(const Series& series, const SweepArgs& args, const fs::path& dir) {
  const int threads = max_threads(series);
  std::string script = "#!/bin/bash\n";
  script += "# granbox sweep " + series.name + ": one Slurm array task per case of " +
            (dir / "sweep.json").string() + ".\n";
  script += "# Submit: sbatch " + (dir / "sweep.sbatch").string() +
            "   (resubmitting skips complete cases, resumes interrupted ones)\n";
  script += "#SBATCH --job-name=granbox-" + series.name + "\n";
  std::string array = "1-";
  array.append(std::to_string(series.cases.size()));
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
  std::cerr << "wrote " << path << ": a " << series.cases.size()
            << "-task Slurm job array; submit it with\n  sbatch " << shell_quote(path) << "\n";
  return 0;
}

// The local pool: N `granbox sweep-case` processes at a time.
class LocalSweep {
 public:
  LocalSweep(const Series& series, fs::path dir, int jobs, bool quiet)
      : series_(series), dir_(std::move(dir)), jobs_(jobs), quiet_(quiet) {}

  int run() {
    std::vector<std::size_t> pending;
    for (std::size_t k = 0; k < series_.cases.size(); ++k) {
      if (fs::exists(dir_ / series_.cases[k].name / "DONE"))
        ++skipped_;
      else
        pending.push_back(k);
    }
    std::cerr << "sweep " << series_.name << ": " << series_.cases.size() << " cases, " << skipped_
              << " already complete, " << pending.size() << " to run on " << jobs_
              << (jobs_ == 1 ? " worker" : " workers") << " -> " << dir_.string() << "\n";
    struct sigaction sa = {};
    sa.sa_handler = on_sweep_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    start_ = std::chrono::steady_clock::now();
    std::size_t next = 0;
    bool forwarded = false;
    auto last_line = start_;
    bool finished_one = false;
    while (next < pending.size() || !running_.empty()) {
      while (!g_sweep_signal.load() && next < pending.size() &&
             static_cast<int>(running_.size()) < jobs_)
        start_case(pending[next++]);
      if (finished_one) {  // after the freed workers took their next cases
        progress(pending.size() - next);
        last_line = std::chrono::steady_clock::now();
        finished_one = false;
      }
      if (g_sweep_signal.load() && !forwarded) {
        for (const auto& [pid, k] : running_) kill(pid, SIGTERM);
        forwarded = true;
      }
      if (running_.empty()) break;
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid > 0) {
        finish_case(pid, status);
        finished_one = true;
        continue;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      // A terminal gets the line redrawn every second; a log file one line a minute.
      const auto every = std::chrono::seconds(isatty(STDERR_FILENO) ? 1 : 60);
      if (!quiet_ && std::chrono::steady_clock::now() - last_line > every) {
        progress(pending.size() - next);
        last_line = std::chrono::steady_clock::now();
      }
    }
    return summarize(pending.size() - next);
  }

 private:
  void start_case(std::size_t k) {
    const std::string self = self_executable();
    const std::vector<std::string> argv = {self, "sweep-case", dir_.string(),
                                           series_.cases[k].name};
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    // sweep-case writes everything to DIR/logs/<case>.log; its one-line outcome is ours.
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start " + self + ": " + std::strerror(rc));
    running_[pid] = k;
    started_at_[k] = std::chrono::steady_clock::now();
    start_fraction_[k] = simulated_fraction(k);  // a resumed run starts part way
  }

  void finish_case(pid_t pid, int status) {
    const std::size_t k = running_.at(pid);
    running_.erase(pid);
    const int code = WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_[k]).count();
    const std::string& name = series_.cases[k].name;
    json record;
    try {
      record = json::parse(read_text(dir_ / "logs" / (name + ".json")));
    } catch (const std::exception&) {
    }
    const std::size_t attempts = record.contains("attempts") ? record["attempts"].size() : 1;
    const std::string log = (dir_ / "logs" / (name + ".log")).string();
    std::string line;
    if (code == 0) {
      ++completed_;
      wall_total_ += wall;
      line = "complete in " + format_duration(wall) + (attempts > 1 ? " (after a retry)" : "");
    } else if (code == 3) {
      busy_.push_back(name);
      line = "running elsewhere (another process holds " + name + ".lock), not started here";
    } else if (code > 128) {
      interrupted_.push_back(name);
      line = "interrupted (exit " + std::to_string(code) + "); the next sweep resumes it";
    } else {
      failed_.push_back(name);
      line = std::string(code == 2 ? "refused as bad input" : "failed") + " (exit " +
             std::to_string(code) + ", " + std::to_string(attempts) +
             (attempts == 1 ? " attempt" : " attempts") + "); log " + log;
    }
    if (isatty(STDERR_FILENO)) std::cerr << "\r\033[K";
    std::cerr << "  " << name << ": " << line << "\n";
  }

  void progress(std::size_t unstarted) {
    if (quiet_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::size_t done = skipped_ + completed_ + failed_.size();
    // Remaining wall time: each running case from its simulated-time rate since it started,
    // each unstarted case at the mean wall time of a whole case; spread over the workers.
    // Runs that end early (far wall, stalled) make it an upper bound.
    double per_case = completed_ > 0 ? wall_total_ / static_cast<double>(completed_) : 0.0;
    double remaining = 0.0, whole_sum = 0.0;
    int rated = 0;
    std::string percents;
    for (const auto& [pid, k] : running_) {
      const double f = simulated_fraction(k);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_[k]).count();
      if (percents.size() < 24)
        percents.append(percents.empty() ? "" : ", ").append(std::to_string(int(100 * f)) + "%");
      const double rate = (f - start_fraction_[k]) / std::max(wall, 1e-9);  // per second
      if (rate > 0) {
        remaining += (1.0 - f) / rate;
        whole_sum += 1.0 / rate;
        ++rated;
      }
    }
    if (per_case == 0.0 && rated > 0) per_case = whole_sum / rated;
    std::string eta = "?";
    if (per_case > 0.0 && (rated == static_cast<int>(running_.size()) || completed_ > 0)) {
      if (rated < static_cast<int>(running_.size()))
        remaining += per_case * static_cast<double>(running_.size() - rated);
      remaining += per_case * static_cast<double>(unstarted);
      eta = format_duration(remaining / jobs_);
    }
    std::ostringstream s;
    s << "sweep " << series_.name << ": " << done << "/" << series_.cases.size() << " done ("
      << skipped_ << " skipped, " << failed_.size() << " failed), " << running_.size() << " running"
      << (percents.empty() ? "" : " (" + percents + ")") << "; elapsed " << format_duration(elapsed)
      << ", ETA " << eta;
    if (isatty(STDERR_FILENO))
      std::cerr << "\r\033[K" << s.str() << std::flush;
    else
      std::cerr << s.str() << "\n";
  }

  // How far case k's run is: the last sample time in its intruders.csv / its duration.
  double simulated_fraction(std::size_t k) const {
    std::ifstream in(dir_ / series_.cases[k].name / "intruders.csv", std::ios::binary);
    if (!in) return 0.0;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    const std::streamoff back = std::min<std::streamoff>(size, 512);
    in.seekg(size - back);
    std::string tail(static_cast<std::size_t>(back), '\0');
    in.read(tail.data(), back);
    const std::size_t end = tail.find_last_of('\n');
    if (end == std::string::npos || end == 0) return 0.0;
    const std::size_t begin = tail.find_last_of('\n', end - 1);
    const std::string line = tail.substr(begin == std::string::npos ? 0 : begin + 1);
    try {
      const double t = std::stod(line);
      return std::clamp(t / series_.cases[k].scene.run.duration, 0.0, 1.0);
    } catch (const std::exception&) {  // the header: no sample yet
      return 0.0;
    }
  }

  int summarize(std::size_t unstarted) {
    if (isatty(STDERR_FILENO) && !quiet_) std::cerr << "\n";
    std::cerr << "sweep " << series_.name << ": " << skipped_ + completed_ << " of "
              << series_.cases.size() << " cases complete (" << skipped_ << " skipped, "
              << completed_ << " run now)";
    if (!failed_.empty()) {
      std::cerr << "; failed:";
      for (const std::string& n : failed_) std::cerr << " " << n;
    }
    if (!busy_.empty()) std::cerr << "; running elsewhere: " << busy_.size();
    if (!interrupted_.empty() || unstarted > 0)
      std::cerr << "; interrupted: " << interrupted_.size() << ", not started: " << unstarted;
    std::cerr << "\n";
    if (const int sig = g_sweep_signal.load()) return 128 + sig;
    return failed_.empty() && interrupted_.empty() && busy_.empty() ? 0 : 1;
  }

  const Series& series_;
  fs::path dir_;
  int jobs_;
  bool quiet_;
  std::map<pid_t, std::size_t> running_;
  std::map<std::size_t, std::chrono::steady_clock::time_point> started_at_;
  std::map<std::size_t, double> start_fraction_;
  std::chrono::steady_clock::time_point start_;
  std::size_t skipped_ = 0, completed_ = 0;
  double wall_total_ = 0;
  std::vector<std::string> failed_, interrupted_, busy_;
};

}  // namespace

Series load_series(const SceneArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  if (!args.engine.empty()) overrides.push_back("run.engine=\"" + args.engine + "\"");
  Series series = read_series_file(args.scene_path, overrides);
  for (const SweepCase& c : series.cases) {
    try {
      validate_packing_request(c.scene);
    } catch (const InputError& e) {
      if (series.form == "scene") throw;
      throw InputError(e.file(), e.line(), e.key(), "case '" + c.name + "': " + e.message());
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
  fs::path dir;
  int jobs = args.jobs;
  try {
    if (!args.emit.empty() && args.emit != "parallel" && args.emit != "slurm")
      throw InputError("", 0, "", "--emit '" + args.emit + "': allowed: parallel, slurm");
    if (args.jobs < 0) throw InputError("", 0, "", "--jobs must be >= 1 (0: automatic)");
    series = load_series(args.series);
    for (const std::string& w : scene_warnings(series.cases.front().scene))
      std::cerr << "warning: " << w << "\n";
    dir = fs::absolute(args.out_dir.empty() ? "runs/" + series.name : args.out_dir)
              .lexically_normal();
    if (jobs == 0) {
      const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      jobs = std::max(1, cores / max_threads(series));
    }
    expand_sweep(series, args, dir);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  try {
    if (args.emit == "parallel") return emit_parallel(series, args, dir, jobs);
    if (args.emit == "slurm") return emit_slurm(series, args, dir);
    return LocalSweep(series, dir, jobs, args.quiet).run();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

// ---- sweep directory helpers (sweep_dir.h) ----

std::vector<SweepDirCase> read_sweep_cases(const std::string& sweep_dir) {
  const fs::path path = fs::path(sweep_dir) / "sweep.json";
  if (!fs::exists(path))
    throw InputError(path.string(), 0, "", "not a sweep directory (no sweep.json)");
  std::vector<SweepDirCase> cases;
  try {
    const json manifest = json::parse(read_text(path));
    for (const json& c : manifest.at("cases"))
      cases.push_back({c.at("name").get<std::string>(), c.value("threads", 1)});
  } catch (const json::exception& e) {
    throw InputError(path.string(), 0, "", std::string("unreadable manifest: ") + e.what());
  }
  return cases;
}

std::string self_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("granbox") : self.string();
}

std::string shell_quote(const std::string& text) {
  const bool plain = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("/._-+=:,@", c);
  });
  if (plain) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace granbox
