#pragma once
// The one CSV format of granbox: a header line of column names that carry their units
// (t_s, drag_N, ...), then one line per row, every value with 10 significant digits (%.10g).
// Written whole-file by the measures (measure/csv.h CsvTable) and row by row by the run
// (output/run_output.h CsvWriter).
#include <cstdio>
#include <string>
#include <vector>

namespace granbox {

// "a,b,c\n".
inline std::string csv_header_line(const std::vector<std::string>& columns) {
  std::string out;
  for (std::size_t k = 0; k < columns.size(); ++k) out += (k ? "," : "") + columns[k];
  out += '\n';
  return out;
}

// Appends "v0,v1,...\n" (%.10g) to out.
inline void append_csv_row(std::string& out, const std::vector<double>& values) {
  char buffer[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.10g", values[k]);
    if (k) out += ',';
    out += buffer;
  }
  out += '\n';
}

}  // namespace granbox
