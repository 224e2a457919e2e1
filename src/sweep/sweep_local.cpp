// The local pool of granbox sweep: N `granbox sweep-case` processes at a time, one line per
// finished case, a progress line with an ETA, SIGINT/SIGTERM passed on to the running cases.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "process/process.h"
#include "scene/sweep.h"
#include "sweep/sweep_dir.h"
#include "sweep/sweep_lock.h"

namespace granbox {
namespace {

// x_m, the third column of an intruders.csv row (t_s,id,x_m,...); -1e300 if unreadable.
double intruder_x(const std::string& row) {
  const std::size_t a = row.find(',');
  const std::size_t b = a == std::string::npos ? a : row.find(',', a + 1);
  if (b == std::string::npos) return -1e300;
  try {
    return std::stod(row.substr(b + 1));
  } catch (const std::exception&) {
    return -1e300;
  }
}

}  // namespace

// How far a case's run is: the larger of its last sample time / its duration and, where it
// stops at the far wall, the distance its leading intruder has covered towards that end
// (a thrust run reaches the wall after a few tenths of its 100 s upper bound).
double run_progress(const std::string& run_dir, const Scene& scene) {
  // The one reader rule (core/bounded_read.h): the head and the tail, never the whole file.
  std::string head, tail;
  try {
    const InputFile file((std::filesystem::path(run_dir) / "intruders.csv").string(),
                         "a case's intruders.csv");
    head = file.read_prefix(64 * 1024);
    const std::uint64_t back = std::min<std::uint64_t>(file.size(), 4096);
    tail = file.read_range(file.size() - back, back);
  } catch (const std::exception&) {
    return 0.0;
  }
  std::istringstream in(head);
  std::string header, line;
  std::getline(in, header);
  double x0 = -1e300;  // the leading centre at the first sample
  std::string first_t;
  while (std::getline(in, line)) {
    const std::string t = line.substr(0, line.find(','));
    if (!first_t.empty() && t != first_t) break;
    first_t = t;
    x0 = std::max(x0, intruder_x(line));
  }
  // The complete rows of the last sample (one per intruder).
  std::vector<std::string> rows;
  std::size_t end = tail.find_last_of('\n');
  while (end != std::string::npos && end > 0) {
    const std::size_t begin = tail.find_last_of('\n', end - 1);
    if (begin == std::string::npos) break;  // a row cut by the tail window
    rows.push_back(tail.substr(begin + 1, end - begin - 1));
    if (rows.back().substr(0, rows.back().find(',')) !=
        rows.front().substr(0, rows.front().find(','))) {
      rows.pop_back();
      break;
    }
    end = begin;
  }
  if (rows.empty()) return 0.0;
  double fraction = 0.0;
  try {
    fraction = std::stod(rows.front()) / scene.run.duration;
  } catch (const std::exception&) {  // the header: no sample yet
    return 0.0;
  }
  const double goal = scene.cell.length_x - scene.run.far_wall_distance;
  if (scene.run.stop_at_far_wall && !first_t.empty() && goal > x0) {
    double x = -1e300;
    for (const std::string& r : rows) x = std::max(x, intruder_x(r));
    fraction = std::max(fraction, (x - x0) / (goal - x0));
  }
  return std::clamp(fraction, 0.0, 1.0);
}

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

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

class LocalSweep {
 public:
  LocalSweep(const Series& series, fs::path dir, int jobs, bool quiet)
      : series_(series), dir_(std::move(dir)), jobs_(jobs), quiet_(quiet) {}

  int run() {
    for (std::size_t k = 0; k < series_.cases.size(); ++k) {
      if (fs::exists(dir_ / series_.cases[k].name / "DONE"))
        ++skipped_;
      else
        pending_.push_back(k);
    }
    std::cerr << "sweep " << series_.name << ": " << series_.cases.size() << " cases, " << skipped_
              << " already complete, " << pending_.size() << " to run on " << jobs_
              << (jobs_ == 1 ? " worker" : " workers") << " -> " << dir_.string() << "\n";
    catch_stop_signals();
    start_ = std::chrono::steady_clock::now();
    bool forwarded = false;
    auto last_line = start_;
    auto last_look = start_;
    bool finished_one = false;
    while (next_ < pending_.size() || !running_.empty() || !waiting_.empty()) {
      while (!stop_signal().load() && next_ < pending_.size() &&
             static_cast<int>(running_.size()) < jobs_)
        start_case(pending_[next_++]);
      if (finished_one) {  // after the freed workers took their next cases
        progress();
        last_line = std::chrono::steady_clock::now();
        finished_one = false;
      }
      if (stop_signal().load() && !forwarded) {
        for (const auto& [pid, k] : running_) kill(pid, SIGTERM);
        forwarded = true;
      }
      if (stop_signal().load()) {
        // Interrupted: the cases another process runs are its own; stop waiting for them.
        for (const auto& [k, w] : waiting_) busy_.push_back(series_.cases[k].name);
        waiting_.clear();
      }
      if (running_.empty() && waiting_.empty() && (next_ == pending_.size() || forwarded)) break;
      int status = 0;
      const pid_t pid = running_.empty() ? 0 : waitpid(-1, &status, WNOHANG);
      if (pid > 0) {
        finish_case(pid, status);
        finished_one = true;
        continue;
      }
      if (!waiting_.empty() &&
          std::chrono::steady_clock::now() - last_look > std::chrono::milliseconds(500)) {
        last_look = std::chrono::steady_clock::now();
        if (look_at_waiting()) {
          finished_one = true;
          continue;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      // A terminal gets the line redrawn every second; a log file one line a minute.
      const auto every = std::chrono::seconds(isatty(STDERR_FILENO) ? 1 : 60);
      if (!quiet_ && std::chrono::steady_clock::now() - last_line > every) {
        progress();
        last_line = std::chrono::steady_clock::now();
      }
    }
    return summarize();
  }

 private:
  std::string lock_path(std::size_t k) const {
    return (dir_ / "logs" / (series_.cases[k].name + ".lock")).string();
  }

  static void print_line(const std::string& name, const std::string& line) {
    if (isatty(STDERR_FILENO)) std::cerr << "\r\033[K";
    std::cerr << "  " << name << ": " << line << "\n";
  }

  void start_case(std::size_t k) {
    const std::string self = self_executable();
    const std::vector<std::string> argv = {self, "sweep-case", dir_.string(),
                                           series_.cases[k].name};
    // sweep-case writes everything to DIR/logs/<case>.log; its one-line outcome is ours. The
    // binary this sweep started with, even where a rebuild has replaced its file since.
    const pid_t pid = spawn(self_exec_file(), argv, ChildOutput::discarded());
    running_[pid] = k;
    started_at_[k] = std::chrono::steady_clock::now();
    started_file_time_[k] = fs::file_time_type::clock::now();
    start_fraction_[k] = simulated_fraction(k);  // a resumed run starts part way
  }

  // The case's logs/<case>.json when it was written since `since` (file times are coarse: a
  // margin of 2 s), else null.
  json fresh_record(const std::string& name, fs::file_time_type since) const {
    const fs::path path = dir_ / "logs" / (name + ".json");
    std::error_code ec;
    const auto written = fs::last_write_time(path, ec);
    if (ec || written + std::chrono::seconds(2) < since) return nullptr;
    try {
      return json::parse(read_text_file(path.string()));
    } catch (const std::exception&) {
      return nullptr;
    }
  }

  void finish_case(pid_t pid, int status) {
    const std::size_t k = running_.at(pid);
    running_.erase(pid);
    const int code = exit_code(status);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_[k]).count();
    const std::string& name = series_.cases[k].name;
    const json record = fresh_record(name, started_file_time_[k]);
    // sweep-case writes its record only when it ran the case, naming itself; one that found
    // the case complete (another process ran it meanwhile) writes none.
    const bool ran_here = record.is_object() && record.contains("runner") &&
                          record["runner"].value("pid", 0LL) == static_cast<long long>(pid) &&
                          record["runner"].value("host", std::string()) == this_host();
    const std::size_t attempts =
        record.is_object() && record.contains("attempts") ? record["attempts"].size() : 1;
    const std::string log = (dir_ / "logs" / (name + ".log")).string();
    std::string line;
    if (code == 0 && !ran_here) {
      elsewhere_.push_back(name);
      line = "complete, run by another process";
    } else if (code == 0) {
      ran_here_.push_back(name);
      wall_total_ += wall;
      line = "complete in " + format_duration(wall) + (attempts > 1 ? " (after a retry)" : "");
    } else if (code == 3) {
      // Another process holds the case's lock: a cooperating sweep (another shell, another
      // machine on the shared directory) is waited for, and how the case ended there read
      // (look_at_waiting); anything else holding it is "running elsewhere".
      Waiting& w = waiting_[k];
      w.since = started_file_time_[k];
      const LockHolder holder = read_lock_holder(lock_path(k));
      if (!holder.alive()) {
        w.unknown_since = std::chrono::steady_clock::now();
        return;  // its line comes when look_at_waiting settles it
      }
      line =
          "running in another process (granbox sweep-case, " + holder.text() + "); waiting for it";
    } else if (code > 128) {
      interrupted_.push_back(name);
      line = "interrupted (exit " + std::to_string(code) + "); the next sweep resumes it";
    } else {
      failed_.push_back(name);
      line = std::string(code == 2 ? "refused as bad input" : "failed") + " (exit " +
             std::to_string(code) + ", " + std::to_string(attempts) +
             (attempts == 1 ? " attempt" : " attempts") + "); log " + log;
    }
    print_line(name, line);
  }

  // The cases another process was running when this sweep came to them. One whose lock is
  // free now is complete (DONE), failed there (its fresh logs/<case>.json says so), or else
  // (interrupted there) taken up here; one whose lock is held, for kUnknownHolder, by what
  // names no live granbox sweep-case is running elsewhere, not waited for (a lock file names
  // nobody for a moment as a sweep-case takes or gives up the lock). Returns whether one was
  // settled.
  bool look_at_waiting() {
    constexpr auto kUnknownHolder = std::chrono::seconds(2);
    bool settled = false;
    for (auto it = waiting_.begin(); it != waiting_.end();) {
      const std::size_t k = it->first;
      const std::string& name = series_.cases[k].name;
      Waiting& w = it->second;
      if (lock_is_held(lock_path(k))) {
        const auto now = std::chrono::steady_clock::now();
        if (read_lock_holder(lock_path(k)).alive()) {
          w.unknown_since.reset();
        } else if (!w.unknown_since) {
          w.unknown_since = now;
        } else if (now - *w.unknown_since > kUnknownHolder) {
          busy_.push_back(name);
          print_line(name, "running elsewhere (another process holds " + name +
                               ".lock), not started here");
          it = waiting_.erase(it);
          settled = true;
          continue;
        }
        ++it;
        continue;
      }
      const json record = fresh_record(name, w.since);
      const std::string status = record.is_object() ? record.value("status", std::string()) : "";
      if (fs::exists(dir_ / name / "DONE")) {
        elsewhere_.push_back(name);
        print_line(name, "complete, run by another process");
      } else if (status == "failed" || status == "bad_input") {
        failed_.push_back(name);
        print_line(name, "failed in another process (" + status + ", exit " +
                             std::to_string(record.value("exit_code", 1)) + "); log " +
                             (dir_ / "logs" / (name + ".log")).string());
      } else {
        pending_.push_back(k);
        print_line(name, "no longer running in another process and not complete: runs here");
      }
      it = waiting_.erase(it);
      settled = true;
    }
    return settled;
  }

  void progress() {
    if (quiet_) return;
    const std::size_t unstarted = pending_.size() - next_;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::size_t done = skipped_ + ran_here_.size() + elsewhere_.size() + failed_.size();
    // Remaining wall time: each running case from its simulated-time rate since it started,
    // each unstarted case at the mean wall time of a whole case; spread over the workers.
    // Runs that end early (far wall, stalled) make it an upper bound.
    const std::size_t completed = ran_here_.size();
    double per_case = completed > 0 ? wall_total_ / static_cast<double>(completed) : 0.0;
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
    if (per_case > 0.0 && (rated == static_cast<int>(running_.size()) || completed > 0)) {
      if (rated < static_cast<int>(running_.size()))
        remaining += per_case * static_cast<double>(running_.size() - rated);
      remaining += per_case * static_cast<double>(unstarted);
      eta = format_duration(remaining / jobs_);
    }
    std::ostringstream s;
    s << "sweep " << series_.name << ": " << done << "/" << series_.cases.size() << " done ("
      << skipped_ << " skipped, " << failed_.size() << " failed), " << running_.size() << " running"
      << (percents.empty() ? "" : " (" + percents + ")");
    if (!waiting_.empty()) s << ", " << waiting_.size() << " in another process";
    s << "; elapsed " << format_duration(elapsed) << ", ETA " << eta;
    if (isatty(STDERR_FILENO))
      std::cerr << "\r\033[K" << s.str() << std::flush;
    else
      std::cerr << s.str() << "\n";
  }

  double simulated_fraction(std::size_t k) const {
    return run_progress((dir_ / series_.cases[k].name).string(), series_.cases[k].scene);
  }

  static std::string names(const std::vector<std::string>& list) {
    std::string text;
    for (const std::string& n : list) text.append(text.empty() ? "" : " ").append(n);
    return text;
  }

  // "sweep S: 4 of 4 cases complete (0 skipped, 2 run here: a b; 2 run by another process: c
  // d)", then what failed, was interrupted or is running elsewhere.
  int summarize() {
    const std::size_t unstarted = pending_.size() - next_;
    if (isatty(STDERR_FILENO) && !quiet_) std::cerr << "\n";
    std::cerr << "sweep " << series_.name << ": " << skipped_ + ran_here_.size() + elsewhere_.size()
              << " of " << series_.cases.size() << " cases complete (" << skipped_ << " skipped, "
              << ran_here_.size() << " run here" << (ran_here_.empty() ? "" : ": ")
              << names(ran_here_) << "; " << elsewhere_.size() << " run by another process"
              << (elsewhere_.empty() ? "" : ": ") << names(elsewhere_) << ")";
    if (!failed_.empty()) std::cerr << "; failed: " << names(failed_);
    if (!busy_.empty()) std::cerr << "; running elsewhere: " << busy_.size();
    if (!interrupted_.empty() || unstarted > 0)
      std::cerr << "; interrupted: " << interrupted_.size() << ", not started: " << unstarted;
    std::cerr << "\n";
    if (const int sig = stop_signal().load()) return 128 + sig;
    return failed_.empty() && interrupted_.empty() && busy_.empty() && unstarted == 0 ? 0 : 1;
  }

  const Series& series_;
  fs::path dir_;
  int jobs_;
  bool quiet_;
  std::vector<std::size_t> pending_;  // the cases to start here, in order; taken up ones last
  std::size_t next_ = 0;              // the next of pending_ to start
  std::map<pid_t, std::size_t> running_;
  struct Waiting {
    fs::file_time_type since;  // when this sweep found the case locked
    std::optional<std::chrono::steady_clock::time_point> unknown_since;  // held, holder unknown
  };
  std::map<std::size_t, Waiting> waiting_;  // the cases another process holds
  std::map<std::size_t, std::chrono::steady_clock::time_point> started_at_;
  std::map<std::size_t, fs::file_time_type> started_file_time_;
  std::map<std::size_t, double> start_fraction_;
  std::chrono::steady_clock::time_point start_;
  std::size_t skipped_ = 0;
  double wall_total_ = 0;
  std::vector<std::string> ran_here_, elsewhere_, failed_, interrupted_, busy_;
};

}  // namespace

int run_local_sweep(const Series& series, const std::string& dir, int jobs, bool quiet) {
  return LocalSweep(series, dir, jobs, quiet).run();
}

}  // namespace granbox
