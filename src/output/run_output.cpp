#include "output/run_output.h"

#include <filesystem>
#include <stdexcept>

#include "core/csv.h"

namespace granbox {

namespace fs = std::filesystem;

void check_run_directory(const std::string& dir, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw std::invalid_argument(dir + ": output path exists and is not a directory");
  if (fs::is_empty(dir, ec)) return;
  if (!force)
    throw std::invalid_argument(dir +
                                ": output directory is not empty; choose another with -o "
                                "or pass --force to replace an earlier run there");
  if (!fs::exists(fs::path(dir) / "scene.toml"))
    throw std::invalid_argument(dir +
                                ": output directory is not empty and holds no earlier "
                                "granbox run (no scene.toml); --force only replaces runs");
}

void prepare_run_directory(const std::string& dir, bool force) {
  check_run_directory(dir, force);
  std::error_code ec;
  if (fs::is_directory(dir, ec))
    for (const auto& entry : fs::directory_iterator(dir)) fs::remove_all(entry.path());
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + dir + "': " + ec.message());
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : file_(path), columns_(columns.size()) {
  pending_ = csv_header_line(columns);
  flush();
}

CsvWriter::CsvWriter(const std::string& path, std::size_t column_count, long long valid_bytes)
    : file_(path, valid_bytes), columns_(column_count) {}

CsvWriter::~CsvWriter() {
  try {
    flush();
  } catch (const std::exception&) {
    // Destructors must not throw; the error was reported by the last explicit flush.
  }
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) throw std::logic_error("CSV row width mismatch in " + path());
  append_csv_row(pending_, values);
}

void CsvWriter::flush() {
  if (pending_.empty()) return;
  file_.append(pending_);  // throws with the file cut back to its last whole row
  pending_.clear();
}

}  // namespace granbox
