#include "output/append_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace granbox {

AppendFile::AppendFile(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create '" + path_ + "': " + std::strerror(errno));
}

AppendFile::AppendFile(std::string path, long long valid_bytes)
    : path_(std::move(path)), committed_(valid_bytes) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path_ + "': " + std::strerror(errno));
  if (::ftruncate(fd_, valid_bytes) != 0 || ::lseek(fd_, valid_bytes, SEEK_SET) < 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error("cannot cut back '" + path_ + "': " + std::strerror(err));
  }
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view records) {
  std::size_t done = 0;
  while (done < records.size()) {
    const ssize_t n = ::write(fd_, records.data() + done, records.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      // Keep the file ending on a whole record.
      if (::ftruncate(fd_, committed_) == 0) ::lseek(fd_, committed_, SEEK_SET);
      throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  committed_ += static_cast<long long>(records.size());
}

}  // namespace granbox
