#pragma once
// What a granbox command wrote in a directory: the record `.granbox_outputs` it keeps there
// (text; one file a line with its size and FNV-1a checksum). Every writer (run, compare,
// analyze, render, report, and sweep for a case's scene.toml) opens the record before it
// writes anything and closes it when it ends; --force then replaces only what the record
// lists and is unchanged since (run_output.h foreign_entries), whatever the names.
//
//   granbox outputs 1
//   command run                 run | compare | analyze | render | report
//   state closed                open: the command is writing, or was stopped before its end
//   source /abs/run/dir         analyze, render: the run they read ("" otherwise)
//   file 8285 3f1c...e2 scene.toml         size, checksum (16 hex digits), relative path
//   dir frames                   a folder it made (which may hold another command's record)
//   external 912345 a1b2...ff /abs/movie.mp4   a file written outside the directory (render
//   --movie)
//
// While a record is open, the entries a command of its kind writes by name (OutputLayout in
// run_output.cpp) count as its own too: a run killed before its end can still be replaced.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace granbox {

inline constexpr const char* kOutputRecordName = ".granbox_outputs";

struct RecordedFile {
  std::string path;  // relative to the directory ("snapshots/snap_000000000.gbs"), or absolute
  std::uint64_t size = 0;
  std::uint64_t checksum = 0;
  bool external = false;  // written outside the directory (an absolute path)
  bool folder = false;    // a folder it made ("dir PATH"; size and checksum 0)
};

struct OutputRecord {
  std::string command;  // run, compare, analyze, render, report
  bool open = true;
  std::string source;
  std::vector<RecordedFile> files;
};

// The record of `dir`; nullopt when there is none. A record that is damaged, not a regular
// file or larger than any record is nullopt too (the directory is then nobody's).
std::optional<OutputRecord> read_output_record(const std::string& dir);

// Writes the record of `dir` atomically, as it is.
void write_output_record(const std::string& dir, const OutputRecord& record);

// Opens the record of `dir` for `command` (state open), keeping the files an earlier record of
// the same command listed (a resume continues them). Throws std::runtime_error on I/O failure.
void open_output_record(const std::string& dir, const std::string& command,
                        const std::string& source = "");

// Closes the record: every regular file under dir (symbolic links not followed; folders
// holding a record of their own are another command's and left out), with its size and
// checksum, plus `external` files; state closed. Best effort where a file vanished meanwhile.
// `keep`, when given, says which files (relative paths) the command may have written: the
// others (a file someone left in a run directory that granbox before records wrote and a
// resume continues) are not recorded, so never become the command's.
void close_output_record(const std::string& dir, const std::string& command,
                         const std::string& source = "",
                         const std::vector<std::string>& external = {},
                         const std::function<bool(const std::string&)>& keep = {});

// Re-records the listed relative paths after this command rewrote them (a sweep's --extend
// rewrites a case's scene.toml and removes its DONE): present ones get their new size and
// checksum, absent ones leave the record. Nothing when dir has no record.
void update_output_record(const std::string& dir, const std::vector<std::string>& paths);

// Size and checksum of a regular file, read piece by piece; false when it cannot be read.
bool file_checksum(const std::string& path, std::uint64_t& size, std::uint64_t& checksum);

}  // namespace granbox
