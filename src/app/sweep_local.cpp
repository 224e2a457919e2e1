// The local pool of granbox sweep: N `granbox sweep-case` processes at a time, one line per
// finished case, a progress line with an ETA, SIGINT/SIGTERM passed on to the running cases.
#include <fcntl.h>
#include <spawn.h>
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
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/command_support.h"
#include "app/sweep_dir.h"
#include "scene/sweep.h"

extern char** environ;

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
  std::ifstream in(std::filesystem::path(run_dir) / "intruders.csv", std::ios::binary);
  if (!in) return 0.0;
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
  in.clear();
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff back = std::min<std::streamoff>(size, 4096);
  in.seekg(size - back);
  std::string tail(static_cast<std::size_t>(back), '\0');
  in.read(tail.data(), back);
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

std::atomic<int> g_sweep_signal{0};
void on_sweep_signal(int sig) { g_sweep_signal.store(sig); }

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
    // The binary this sweep started with, even where a rebuild has replaced its file since.
    const int rc = posix_spawn(&pid, self_exec_file(), &actions, nullptr, args.data(), environ);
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
      record = json::parse(read_text_file(dir_ / "logs" / (name + ".json")));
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

  double simulated_fraction(std::size_t k) const {
    return run_progress((dir_ / series_.cases[k].name).string(), series_.cases[k].scene);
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

int run_local_sweep(const Series& series, const std::string& dir, int jobs, bool quiet) {
  return LocalSweep(series, dir, jobs, quiet).run();
}

}  // namespace granbox
