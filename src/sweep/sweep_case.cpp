// granbox sweep-case SWEEP_DIR CASE: one case of an expanded sweep, the unit of work that
// the local sweep, GNU parallel job lines and Slurm array tasks all run.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/error.h"
#include "process/process.h"
#include "sweep/sweep_dir.h"
#include "sweep/sweep_lock.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr int kMaxAttempts = 2;  // a failed case is retried once
constexpr int kCaseBusy = 3;     // another process holds the case's lock

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buffer;
}

// Starts this granbox executable (self_exec_file) with argv, stdout and stderr appended to
// log_fd, waits for it (forwarding SIGINT / SIGTERM received meanwhile); returns its exit
// code, 128+signal when it was killed.
int run_child(const std::vector<std::string>& argv, int log_fd) {
  return wait_child(spawn(self_exec_file(), argv, ChildOutput::to_fd(log_fd)));
}

// Empties the lock file (it no longer names a running process) and releases the lock.
void release_lock(int lock_fd) {
  if (::ftruncate(lock_fd, 0) != 0) {  // best effort
  }
  ::close(lock_fd);
}

std::string outcome_name(int code) {
  if (code == 0) return "completed";
  if (code == 2) return "bad_input";
  if (code > 128) return "interrupted";
  return "failed";
}

}  // namespace

int sweep_case_command(const std::string& sweep_dir, const std::string& case_name, int index) {
  std::string name = case_name;
  try {
    const std::vector<SweepDirCase> cases = read_sweep_cases(sweep_dir);
    if (name.empty()) {
      if (index < 1 || index > static_cast<int>(cases.size()))
        throw InputError(sweep_dir + "/sweep.json", 0, "",
                         "case index " + std::to_string(index) + " is outside 1-" +
                             std::to_string(cases.size()));
      name = cases[index - 1].name;
    }
    bool known = false;
    for (const SweepDirCase& c : cases) known = known || c.name == name;
    if (!known) throw InputError(sweep_dir + "/sweep.json", 0, "", "no case named '" + name + "'");
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const fs::path run_dir = fs::path(sweep_dir) / name;
  if (fs::exists(run_dir / "DONE")) {
    std::cerr << name << ": complete (DONE), skipped\n";
    return 0;
  }

  catch_stop_signals();

  const fs::path logs = fs::path(sweep_dir) / "logs";
  std::error_code logs_ec;
  fs::create_directories(logs, logs_ec);
  // One process per case at a time (two cooperating sweeps, a local sweep and a Slurm array on
  // the same directory, say). The lock is inherited by the run, so it holds while the run
  // does; it names this process (app/sweep_lock.h), so that a cooperating sweep waits for it.
  const std::string lock_path = (logs / (name + ".lock")).string();
  const int lock_fd = ::open(lock_path.c_str(), O_WRONLY | O_CREAT, 0644);
  bool locked = false;
  // A cooperating sweep may test the lock for a moment (lock_is_held): try again briefly.
  for (int attempt = 0; lock_fd >= 0 && attempt < 3 && !locked; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    locked = ::flock(lock_fd, LOCK_EX | LOCK_NB) == 0;
  }
  if (!locked) {
    std::cerr << name << ": " << (lock_fd < 0 ? "cannot open " + lock_path : "running elsewhere")
              << " (" << lock_path << "), not started here\n";
    return kCaseBusy;
  }
  const std::string holder = lock_holder_line();
  if (::ftruncate(lock_fd, 0) != 0 || ::pwrite(lock_fd, holder.data(), holder.size(), 0) < 0) {
    // Best effort: without it a cooperating sweep reports the case as running elsewhere.
  }
  // Another process may have completed the case between the check above and the lock.
  if (fs::exists(run_dir / "DONE")) {
    release_lock(lock_fd);
    std::cerr << name << ": complete (DONE), skipped\n";
    return 0;
  }
  if (!fs::exists(run_dir / "scene.toml") && !fs::exists(run_dir / "checkpoint.bin")) {
    release_lock(lock_fd);
    std::cerr << "error: " << run_dir.string()
              << ": no scene.toml; expand the sweep again with granbox sweep\n";
    return 2;
  }
  const std::string log_path = (logs / (name + ".log")).string();
  const int log_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    std::cerr << "error: cannot open " << log_path << ": " << std::strerror(errno) << "\n";
    release_lock(lock_fd);
    return 1;
  }
  const std::string self = self_executable();
  // Who ran the case: a local sweep tells the cases it ran from those another process ran.
  json record = {{"case", name},
                 {"runner", {{"pid", static_cast<long long>(getpid())}, {"host", this_host()}}},
                 {"attempts", json::array()}};
  int code = 1;
  bool resume_failed = false;
  for (int attempt = 1; attempt <= kMaxAttempts; ++attempt) {
    std::vector<std::string> argv;
    // A checkpoint is resumed; when resuming failed, the retry starts the case afresh.
    const bool resume = fs::exists(run_dir / "checkpoint.bin") && !resume_failed;
    if (resume)
      argv = {self, "run", "--resume", run_dir.string(), "-q"};
    else
      argv = {self,      "run", (run_dir / "scene.toml").string(), "-o", run_dir.string(),
              "--force", "-q"};
    std::string command;
    for (const std::string& a : argv)
      command.append(command.empty() ? "" : " ").append(shell_quote(a));
    const std::string header =
        "== " + utc_now() + " attempt " + std::to_string(attempt) + ": " + command + "\n";
    if (::write(log_fd, header.data(), header.size()) < 0) { /* the log is best effort */
    }
    const auto start = std::chrono::steady_clock::now();
    const std::string started = utc_now();
    const fs::file_time_type before = fs::file_time_type::clock::now();
    try {
      code = run_child(argv, log_fd);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      code = 1;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (code == 0 && !fs::exists(run_dir / "DONE")) code = 1;  // a run that says so writes DONE
    record["attempts"].push_back(
        {{"command", command}, {"exit_code", code}, {"wall_s", wall}, {"started", started}});
    std::string footer = "== exit ";
    footer.append(std::to_string(code)).append(" (").append(outcome_name(code)).append(")");
    if (code != 0) {  // runs are quiet (-q): the reason is in their summary
      try {
        const fs::path summary_path = run_dir / "summary.json";
        if (fs::last_write_time(summary_path) < before) throw std::runtime_error("stale");
        const json summary = json::parse(
            read_bounded(summary_path.string(), "a run summary", kJsonFileLimit, "a summary.json"));
        footer.append(": ").append(summary.value("end_reason", std::string()));
      } catch (const std::exception&) {
      }
    }
    footer.append("\n");
    if (::write(log_fd, footer.data(), footer.size()) < 0) {
    }
    // Bad input will not improve, and an interruption asked by the user is not retried; a
    // refused resume (a damaged checkpoint or snapshot, one of another run) starts afresh.
    if (code == 0 || (code == 2 && !resume) || stop_signal().load()) break;
    resume_failed = resume;
  }
  ::close(log_fd);
  record["status"] = outcome_name(code);
  record["exit_code"] = code;
  try {
    write_file_atomic((logs / (name + ".json")).string(), record.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  release_lock(lock_fd);
  const std::size_t attempts = record["attempts"].size();
  std::cerr << name << ": " << outcome_name(code) << " (exit " << code << ", " << attempts
            << (attempts == 1 ? " attempt" : " attempts") << "; log " << log_path << ")\n";
  return code;
}

}  // namespace granbox
