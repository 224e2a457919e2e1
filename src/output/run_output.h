#pragma once
// The run directory and its plain-text outputs. Every writer reports I/O failure (full
// disk, unwritable file) as std::runtime_error naming the file; what was already written
// stays valid: CSV rows are written whole and flushed at each sample, JSON files atomically.
//
// granbox never deletes or overwrites what it did not write: --force replaces only what a
// granbox command recorded writing in a directory (OutputLayout, below; output_record.h),
// and refuses a directory that also holds anything else, before anything is removed.
#include <string>
#include <vector>

#include "output/append_file.h"

namespace granbox {

// The kinds of output directory, one per writing command: what --force may replace there.
//  run:      a run directory (granbox run), which may also hold what granbox analyze
//            (analysis/), render (render/) and report (report/) write into it by default.
//  compare:  a comparison's directory (granbox compare): the two engines' run directories
//            box2d/ and dem/ beside its own files.
//  analysis: a granbox analyze output directory.
//  frames:   a granbox render frame directory (frame_NNNNNN.png).
//  report:   a granbox report directory.
// What a command wrote is its record (output/output_record.h: names, sizes, checksums), kept
// in the directory; --force replaces what the record lists and is unchanged since, and, while
// the record is open (a command stopped before its end), the names the command writes there
// (the layout's list in run_output.cpp). A folder holding a record of its own is another
// command's: granbox's where the outer kind may hold it (a run's analysis/, a comparison's
// runs), foreign otherwise.
enum class OutputLayout { run, compare, analysis, frames, report };

// True when `name` is an entry granbox writes directly in a directory of `layout` (a file,
// or a folder such as "snapshots"), whatever its contents.
bool granbox_writes_entry(OutputLayout layout, const std::string& name);

// The entries under `dir` that are not granbox's as `layout` (above): paths relative to dir,
// a folder with a trailing '/' (not descended), with the reason where there is one, sorted.
// A symbolic link, a special file, a file changed since its record, or a directory without a
// record of `layout` ("."), is foreign. Empty when dir is absent.
std::vector<std::string> foreign_entries(const std::string& dir, OutputLayout layout);

// Throws InputError (file = dir, exit code 2) when foreign_entries(dir, layout) is not
// empty, or dir holds no record or another command's: `what` (e.g. "--force replaces only
// an earlier granbox run"), the first few foreign entries and their count, and what to do.
// Touches nothing.
void refuse_foreign_entries(const std::string& dir, OutputLayout layout, const std::string& what);

// Removes from dir what is granbox's there as `layout` (above), and nothing else: files, a
// folder only once it is empty, the records last. DONE goes first, so that a removal cut
// short never leaves a directory that looks like a complete run. Call refuse_foreign_entries
// first.
void remove_granbox_outputs(const std::string& dir, OutputLayout layout);

// Closes dir's record (output_record.h) for the command of `layout`, recording only the files
// whose names that command writes (OutputLayout): what else is there never becomes its own.
void close_layout_record(const std::string& dir, OutputLayout layout,
                         const std::string& source = "",
                         const std::vector<std::string>& external = {});

// Throws InputError (exit code 2) when the output directory `dir` is a symbolic link: granbox
// never writes through one into a place outside the directory named.
void refuse_symlinked_output(const std::string& dir);

// Whether `dir` may hold a new run (or comparison, with layout compare); touches nothing.
// Refuses (std::invalid_argument or InputError, message for the user; exit code 2) a symbolic
// link, an existing non-empty directory unless `force`, and with `force` anything but an
// earlier run (comparison) that holds only what its record lists, naming what else is there.
void check_run_directory(const std::string& dir, bool force,
                         OutputLayout layout = OutputLayout::run);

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
// lock, with `force` removes what an earlier run wrote there (remove_granbox_outputs),
// nothing else, and opens the directory's record (output_record.h). The lock is held until
// the returned object goes.
[[nodiscard]] RunDirectoryLock prepare_run_directory(const std::string& dir, bool force,
                                                     OutputLayout layout = OutputLayout::run);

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
