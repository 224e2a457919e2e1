#include "measure/csv.h"

#include "core/atomic_file.h"
#include "core/csv.h"

namespace granbox {

std::string CsvTable::text() const {
  std::string out = csv_header_line(header);
  for (const std::vector<double>& row : rows) append_csv_row(out, row);
  return out;
}

void CsvTable::write(const std::string& path) const { write_file_atomic(path, text()); }

}  // namespace granbox
