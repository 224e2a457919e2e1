#pragma once
// What the granbox subcommands share: the exit code of refused input, the path of this
// executable (for the granbox processes that compare and sweep start or emit), and why a run
// directory's run ended.
#include <functional>
#include <string>

namespace granbox {

// Runs `checks`, everything of a command that can be bad input, before anything is written.
// Returns 0 when they pass; otherwise prints "error: <what>" on stderr and returns 2 for bad
// input (InputError, or std::invalid_argument: a refused output directory) and 1 for any
// other error (commands.h, exit codes).
int check_input(const std::function<void()>& checks);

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

// summary.json's end_reason of the run in run_dir ("duration", "far_wall", "stalled", ...);
// "" when there is no readable summary.
std::string run_end_reason(const std::string& run_dir);

}  // namespace granbox
