#include "core/bounded_read.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/byte_codec.h"
#include "core/error.h"

namespace granbox {
namespace {

constexpr std::uint64_t kPiece = 1 * kMiB;  // one read() at most

std::string kind_of(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  return "not a regular file";
}

}  // namespace

std::string human_bytes(std::uint64_t bytes) {
  static const char* const kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1000.0 && u < 6) {
    v /= 1000.0;
    ++u;
  }
  char text[32];
  if (u == 0)
    std::snprintf(text, sizeof text, "%llu B", static_cast<unsigned long long>(bytes));
  else
    std::snprintf(text, sizeof text, v < 10 ? "%.1f %s" : "%.0f %s", v, kUnits[u]);
  return text;
}

std::string non_regular_kind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  return kind_of(st.st_mode);
}

InputFile::InputFile(const std::string& path, const std::string& what) : path_(path), what_(what) {
  // O_NONBLOCK: opening a FIFO without a writer would wait forever; a regular file ignores it.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) {
    const int err = errno;
    if (err == ENXIO)  // a FIFO or socket nobody writes to, refused by open itself
      throw InputError(path, 0, "", "is not a regular file (" + what + " is read from one)");
    throw InputError(path, 0, "", "cannot open " + what + ": " + std::strerror(err));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, 0, "", "cannot read " + what + ": " + std::strerror(err));
  }
  if (const std::string kind = kind_of(st.st_mode); !kind.empty()) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, 0, "",
                     "is " + kind + ", not a regular file (" + what +
                         " is read only from a regular file, or a symbolic link to one)");
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void InputFile::require_at_most(std::uint64_t limit, const std::string& limit_what) const {
  if (size_ <= limit) return;
  throw InputError(path_, 0, "",
                   "is " + human_bytes(size_) + " (" + std::to_string(size_) + " bytes) where " +
                       limit_what + " is at most " + human_bytes(limit) + " (" +
                       std::to_string(limit) + " bytes); not read (" + what_ + ")");
}

std::string InputFile::read_range(std::uint64_t offset, std::uint64_t n) const {
  std::string out;
  out.reserve(static_cast<std::size_t>(std::min(n, size_)));
  std::string piece;
  while (out.size() < n) {
    const std::uint64_t want = std::min<std::uint64_t>(kPiece, n - out.size());
    piece.resize(static_cast<std::size_t>(want));
    const ssize_t got =
        ::pread(fd_, piece.data(), piece.size(), static_cast<off_t>(offset + out.size()));
    if (got < 0) {
      if (errno == EINTR) continue;
      throw InputError(path_, 0, "", "cannot read " + what_ + ": " + std::strerror(errno));
    }
    if (got == 0) break;  // shrank since it was opened: what is there
    out.append(piece.data(), static_cast<std::size_t>(got));
  }
  return out;
}

std::uint64_t InputFile::checksum_prefix(std::uint64_t n, std::uint64_t& got) const {
  std::uint64_t h = kFnvOffset;
  got = 0;
  while (got < n) {
    const std::string piece = read_range(got, std::min<std::uint64_t>(kPiece, n - got));
    if (piece.empty()) break;
    h = fnv1a64(piece, h);
    got += piece.size();
  }
  return h;
}

std::string InputFile::read_prefix(std::uint64_t n) const { return read_range(0, n); }

std::string InputFile::read_all(std::uint64_t limit, const std::string& limit_what) const {
  require_at_most(limit, limit_what);
  // One byte past the size tells a file that grew since fstat; it is refused, not followed.
  std::string out = read_range(0, std::min(limit, size_) + 1);
  if (out.size() > limit || out.size() > size_)
    throw InputError(path_, 0, "",
                     "grew while it was read (" + what_ +
                         " must not change while granbox "
                         "reads it)");
  return out;
}

std::string read_bounded(const std::string& path, const std::string& what, std::uint64_t limit,
                         const std::string& limit_what) {
  return InputFile(path, what).read_all(limit, limit_what);
}

}  // namespace granbox
