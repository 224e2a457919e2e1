#include "measure/csv.h"

#include <cstdio>

#include "core/atomic_file.h"

namespace granbox {

std::string CsvTable::text() const {
  std::string out;
  for (std::size_t k = 0; k < header.size(); ++k) out += (k ? "," : "") + header[k];
  out += '\n';
  char buf[32];
  for (const std::vector<double>& row : rows) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      std::snprintf(buf, sizeof(buf), "%.10g", row[k]);
      if (k) out += ',';
      out += buf;
    }
    out += '\n';
  }
  return out;
}

void CsvTable::write(const std::string& path) const { write_file_atomic(path, text()); }

}  // namespace granbox
