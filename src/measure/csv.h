#pragma once
// A small numeric table written whole (atomically) in the one CSV format (core/csv.h: header
// names carry units, e.g. t_s; values with 10 significant digits).
#include <string>
#include <vector>

namespace granbox {

struct CsvTable {
  std::vector<std::string> header;        // column names with units
  std::vector<std::vector<double>> rows;  // each as long as header

  std::string text() const;
  // Writes atomically; throws std::runtime_error on I/O failure.
  void write(const std::string& path) const;
};

}  // namespace granbox
