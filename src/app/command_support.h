#pragma once
// What the granbox subcommands share: the exit code of refused input and why a run
// directory's run ended (this executable and its child processes: process/process.h).
#include <filesystem>
#include <functional>
#include <string>

namespace granbox {

// Runs `checks`, everything of a command that can be bad input, before anything is written.
// Returns 0 when they pass; otherwise prints "error: <what>" on stderr and returns 2 for bad
// input (InputError, or std::invalid_argument: a refused output directory) and 1 for any
// other error (commands.h, exit codes).
int check_input(const std::function<void()>& checks);

// summary.json's end_reason of the run in run_dir ("duration", "far_wall", "stalled", ...);
// "" when there is no readable summary.
std::string run_end_reason(const std::string& run_dir);

// The absolute path, symbolic links of its existing part resolved, without "." / ".." or a
// trailing separator: two spellings of one directory compare equal (analyze's and render's
// targets, and the source run their records name).
std::filesystem::path resolved_path(const std::filesystem::path& p);

}  // namespace granbox
