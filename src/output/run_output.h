#pragma once
// The run directory and its plain-text outputs. Every writer reports I/O failure (full
// disk, unwritable file) as std::runtime_error naming the file; what was already written
// stays valid: CSV rows are written whole and flushed at each sample, JSON files atomically.
//
// granbox never deletes or overwrites what it did not write: --force replaces only the
// entries a granbox command writes in a directory (OutputLayout, below), and refuses a
// directory that also holds anything else, before anything is removed.
#include <string>
#include <vector>

#include "output/append_file.h"

namespace granbox {

// What granbox writes in a directory of one kind: what --force may replace there.
//  run:      a run directory (granbox run; also granbox compare's directory, which holds the
//            two engines' run directories box2d/ and dem/ beside its own files), with what
//            granbox analyze (analysis/) and granbox render (render/) add to it by default.
//  analysis: a granbox analyze output directory.
//  frames:   a granbox render frame directory (frame_NNNNNN.png).
// Inside the folders a layout owns (snapshots/, fields/, frames/, dumps/, ...) only the file
// names granbox writes there are its own; a file also owns its atomic write's NAME.tmp.
enum class OutputLayout { run, analysis, frames };

// True when `name` is an entry granbox writes directly in a directory of `layout` (a file,
// or a folder such as "snapshots"), whatever its contents.
bool granbox_writes_entry(OutputLayout layout, const std::string& name);

// The entries under `dir` that granbox did not write as `layout`: paths relative to dir,
// a folder with a trailing '/' (not descended), sorted. A symbolic link, or a file where
// granbox writes a folder (and the reverse), is foreign too. Empty when dir is absent.
std::vector<std::string> foreign_entries(const std::string& dir, OutputLayout layout);

// Throws InputError (file = dir, exit code 2) when foreign_entries(dir, layout) is not
// empty: `what` (e.g. "--force replaces only an earlier granbox run"), the first few foreign
// entries and their count, and what to do. Touches nothing.
void refuse_foreign_entries(const std::string& dir, OutputLayout layout, const std::string& what);

// Removes from dir what granbox writes there as `layout`, and nothing else: files by name, a
// folder only once it is empty. DONE goes first, so that a removal cut short never leaves a
// directory that looks like a complete run. Call refuse_foreign_entries first.
void remove_granbox_outputs(const std::string& dir, OutputLayout layout);

// Whether `dir` may hold a new run; touches nothing. Refuses (std::invalid_argument or
// InputError, message for the user; exit code 2) an existing non-empty directory unless
// `force`, and with `force` anything but an earlier granbox run directory (one holding
// scene.toml) that holds only what granbox wrote (OutputLayout::run), naming what else is
// there.
void check_run_directory(const std::string& dir, bool force);

// An exclusive lock on a run directory (flock on the directory itself; best effort where the
// file system has none), held for as long as a granbox process writes there, so that two
// processes never write one run directory at once. Throws InputError (exit code 2) when
// another process holds it.
class RunDirectoryLock {
 public:
  RunDirectoryLock() = default;
  explicit RunDirectoryLock(const std::string& dir);
  RunDirectoryLock(RunDirectoryLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RunDirectoryLock& operator=(RunDirectoryLock&& other) noexcept;
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;
  ~RunDirectoryLock();

 private:
  int fd_ = -1;
};

// Creates `dir` for a new run after check_run_directory, locks it, checks it again under the
// lock, and with `force` removes what an earlier run wrote there (remove_granbox_outputs),
// nothing else. The lock is held until the returned object goes.
[[nodiscard]] RunDirectoryLock prepare_run_directory(const std::string& dir, bool force);

// A CSV file written row by row in the one CSV format (core/csv.h); the header names every
// column with its unit (t_s, x_m, ...).
class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns);
  // Continues an existing file: cuts it back to its first valid_bytes bytes (a row boundary
  // recorded earlier with bytes_written()) and appends from there.
  CsvWriter(const std::string& path, std::size_t column_count, long long valid_bytes);
  ~CsvWriter();

  // Appends one row to the buffer.
  void row(const std::vector<double>& values);
  // Writes the buffered rows. On failure the file is cut back to its last complete row and
  // std::runtime_error names the file and the system error (output/append_file.h).
  void flush();
  const std::string& path() const { return file_.path(); }
  // Bytes written to the file so far (always a whole number of rows).
  long long bytes_written() const { return file_.bytes(); }

 private:
  AppendFile file_;
  std::size_t columns_ = 0;
  std::string pending_;  // complete rows not yet written
};

}  // namespace granbox
