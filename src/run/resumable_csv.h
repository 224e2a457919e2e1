#pragma once
// A CSV file that a run appends a row to at each sample and that a resume continues: a
// checkpoint records the valid length and the checksum of those bytes, and a resume cuts the
// file back to it after checking that they are still what was written (intruders.csv,
// engine.csv).
#include <memory>
#include <string>
#include <vector>

#include "output/run_output.h"

namespace granbox {

class ResumableCsv {
 public:
  ResumableCsv(std::string path, std::vector<std::string> columns);

  void row(const std::vector<double>& values);  // creates the file (header) on the first row
  void flush();
  std::string save_state();                      // flushes; the valid length and its checksum
  void restore_state(const std::string& bytes);  // throws when check_saved does
  // Why the state `bytes` cannot continue the file at `path` (cut short, or its rows changed
  // since); "" when it can.
  static std::string check_saved(const std::string& path, const std::string& bytes);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::unique_ptr<CsvWriter> csv_;
};

}  // namespace granbox
