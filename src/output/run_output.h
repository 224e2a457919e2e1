#pragma once
// The run directory and its plain-text outputs. Every writer reports I/O failure (full
// disk, unwritable file) as std::runtime_error naming the file; what was already written
// stays valid: CSV rows are written whole and flushed at each sample, JSON files atomically.
#include <string>
#include <vector>

#include "output/append_file.h"

namespace granbox {

// Whether `dir` may hold a new run; touches nothing. Refuses (std::invalid_argument, message
// for the user) an existing non-empty directory unless `force`, and with `force` anything but
// an earlier granbox run directory (one holding scene.toml).
void check_run_directory(const std::string& dir, bool force);

// Creates `dir` for a new run after check_run_directory; with `force` an earlier run there
// is emptied.
void prepare_run_directory(const std::string& dir, bool force);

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
