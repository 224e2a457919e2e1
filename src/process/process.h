#pragma once
// The one place where granbox handles processes: its own executable, the stop signals, and
// the child processes it starts (sweep-case runs, compare's two runs, the report's Python,
// the comparison plot). Every command that must stop cleanly on SIGINT/SIGTERM catches them
// here and reads stop_signal(); every child is started by spawn() and reaped by wait_child().
#include <sys/types.h>

#include <atomic>
#include <string>
#include <vector>

namespace granbox {

// Path of this granbox executable (/proc/self/exe; "granbox" when it cannot be read). When the
// file was replaced since this process started (a rebuild), the path it had, without the
// kernel's " (deleted)".
std::string self_executable();

// The file to execute to start this same executable again: "/proc/self/exe" on Linux, which
// is this process's own binary even after a rebuild replaced the file at self_executable()
// (a sweep running while its build is updated keeps starting the binary it began with: all
// its cases on one build); self_executable() where /proc is absent. Give self_executable()
// as argv[0] (what logs show).
const char* self_exec_file();

// The signal (SIGINT or SIGTERM) that asked this process to stop; 0 until one came.
std::atomic<int>& stop_signal();

// From now on SIGINT and SIGTERM only record themselves in stop_signal(): the command stops
// at its next check (a run writes its checkpoint, a sweep or compare forwards the signal).
void catch_stop_signals();

// Where a child's stdout and stderr go.
struct ChildOutput {
  enum class Kind { inherit, file, fd, discard } kind = Kind::inherit;
  std::string path;  // file: created or truncated
  int fd = -1;       // fd: appended to (the caller keeps it open)
  static ChildOutput to_file(std::string p) { return {Kind::file, std::move(p), -1}; }
  static ChildOutput to_fd(int f) { return {Kind::fd, "", f}; }
  static ChildOutput discarded() { return {Kind::discard, "", -1}; }
};

// Starts `file` with argv (argv[0] included) and this environment; returns its pid. Throws
// std::runtime_error naming argv[0] when it cannot start.
pid_t spawn(const std::string& file, const std::vector<std::string>& argv,
            const ChildOutput& output = {});

// The exit code of a wait status: the child's, or 128 + the signal that ended it.
int exit_code(int status);

// Waits for the child to end; its exit code (exit_code). With forward, a stop signal this
// process receives meanwhile is passed on to the child once.
int wait_child(pid_t pid, bool forward = true);

}  // namespace granbox
