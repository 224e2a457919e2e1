#pragma once
// The one reader rule of granbox, for every file it reads (scene, packing, checkpoint,
// snapshot, summary, sweep.json, CSV tails, locks): a regular file, or a symbolic link to one,
// opened without blocking (a FIFO never stalls the open); its size checked against what the
// file can be (its kind's limit, or what its header and the scene say) before a byte is
// read; read in bounded pieces, never more than the limit even if it grows meanwhile.
// Anything else is refused at once with an InputError (exit code 2) naming the file and what
// it is: "is a FIFO, not a regular file", "is 30 GB where this run's checkpoint is at most
// 2.1 MB". No input makes granbox hold more than the limit it states.
#include <cstdint>
#include <string>

namespace granbox {

// Limits for files whose size is not set by a scene (each a generous multiple of the
// largest such file a granbox command writes).
inline constexpr std::uint64_t kMiB = 1024 * 1024;
inline constexpr std::uint64_t kSceneFileLimit = 8 * kMiB;   // a scene or series (TOML)
inline constexpr std::uint64_t kJsonFileLimit = 64 * kMiB;   // summary.json, sweep.json
inline constexpr std::uint64_t kSmallFileLimit = 64 * 1024;  // a lock, a log record, a head

// "1.5 kB", "2.1 MB", "30 GB" (decimal units, as `ls -lh --si`).
std::string human_bytes(std::uint64_t bytes);

// An open input file that passed the rule: a regular file (symbolic links followed), its
// size known. Throws InputError(path) for a missing or unreadable file (with the system's
// reason), a FIFO, a device, a socket or a directory.
class InputFile {
 public:
  InputFile(const std::string& path, const std::string& what);
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  const std::string& path() const { return path_; }
  std::uint64_t size() const { return size_; }

  // Refuses the file (InputError) when it is larger than `limit` bytes; `limit_what` says
  // where the limit comes from ("a scene file", "this run's checkpoint", "a snapshot of
  // this run's 484 disks").
  void require_at_most(std::uint64_t limit, const std::string& limit_what) const;

  // The first min(n, size) bytes, in bounded pieces (a short read is retried; a file that
  // shrinks meanwhile gives what is there).
  std::string read_prefix(std::uint64_t n) const;
  // The whole file after require_at_most(limit, ...): never more than limit bytes, even if
  // the file grew since it was opened.
  std::string read_all(std::uint64_t limit, const std::string& limit_what) const;
  // Bytes [offset, offset + n), bounded the same way.
  std::string read_range(std::uint64_t offset, std::uint64_t n) const;
  // The FNV-1a checksum (core/byte_codec.h) of the first min(n, size) bytes, read piece by
  // piece (memory bounded whatever n is); `got` receives how many bytes it covers.
  std::uint64_t checksum_prefix(std::uint64_t n, std::uint64_t& got) const;

 private:
  std::string path_;
  std::string what_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// The whole file at `path` under the rule (InputFile + read_all).
std::string read_bounded(const std::string& path, const std::string& what, std::uint64_t limit,
                         const std::string& limit_what);

// "a FIFO", "a character device", ... for a path that exists and is not a regular file
// (symbolic links followed); "" for a regular file or a path that does not exist.
std::string non_regular_kind(const std::string& path);

}  // namespace granbox
