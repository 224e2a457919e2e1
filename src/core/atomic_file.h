#pragma once
// The one atomic write of granbox (run outputs, packing files, snapshots, fields, frames):
// files that are either complete or absent. Write to a temporary file beside the target,
// fsync, rename over the target. A full disk or an unwritable directory throws
// std::runtime_error naming the path and the system error; the old file (if any) stays and
// no temporary file is left behind.
#include <cstddef>
#include <string>
#include <string_view>

namespace granbox {

void write_file_atomic(const std::string& path, std::string_view contents);

// A note file whose blocks are reserved when it is made (posix_fallocate), so that a run can
// still say what went wrong after the disk filled: write() overwrites the reserved bytes in
// place and cuts the file to the text (neither needs a free block). discard() removes it;
// so does the destructor unless something was written. Every call is best effort and never
// throws (the note is what is left when everything else failed).
class ReservedNote {
 public:
  ReservedNote() = default;
  // The file holds `initial` (padded with spaces to the reserved size) until write().
  ReservedNote(std::string path, std::string_view initial, std::size_t bytes = 8192);
  ReservedNote(const ReservedNote&) = delete;
  ReservedNote& operator=(const ReservedNote&) = delete;
  ~ReservedNote();
  bool reserved() const { return fd_ >= 0; }
  void write(std::string_view text);  // at most the reserved bytes are kept
  void discard();

 private:
  std::string path_;
  int fd_ = -1;
  std::size_t bytes_ = 0;
  bool written_ = false;
};

}  // namespace granbox
