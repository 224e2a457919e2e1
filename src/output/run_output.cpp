#include "output/run_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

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
    : path_(path), columns_(columns.size()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create '" + path + "': " + std::strerror(errno));
  for (std::size_t k = 0; k < columns.size(); ++k) pending_ += (k ? "," : "") + columns[k];
  pending_ += '\n';
  flush();
}

CsvWriter::CsvWriter(const std::string& path, std::size_t column_count, long long valid_bytes)
    : path_(path), columns_(column_count), committed_(valid_bytes) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  if (::ftruncate(fd_, valid_bytes) != 0 || ::lseek(fd_, valid_bytes, SEEK_SET) < 0)
    throw std::runtime_error("cannot cut back '" + path + "': " + std::strerror(errno));
}

CsvWriter::~CsvWriter() {
  if (fd_ >= 0) {
    try {
      flush();
    } catch (const std::exception&) {
      // Destructors must not throw; the error was reported by the last explicit flush.
    }
    ::close(fd_);
  }
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) throw std::logic_error("CSV row width mismatch in " + path_);
  char buffer[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.9g", values[k]);
    if (k) pending_ += ',';
    pending_ += buffer;
  }
  pending_ += '\n';
}

void CsvWriter::flush() {
  if (pending_.empty()) return;
  write_all(pending_);
  committed_ += static_cast<long long>(pending_.size());
  pending_.clear();
}

void CsvWriter::write_all(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      // Keep the file ending on a complete row.
      if (::ftruncate(fd_, committed_) == 0) ::lseek(fd_, committed_, SEEK_SET);
      throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace granbox
