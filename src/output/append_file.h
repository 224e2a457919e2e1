#pragma once
// A file that grows by whole records (CSV rows, dump frames): each append is written whole or,
// when the write fails (full disk), the file is cut back to the end of the last whole record
// and std::runtime_error names the file and the system error. What was written stays valid.
#include <string>
#include <string_view>

namespace granbox {

class AppendFile {
 public:
  // Creates (or empties) the file.
  explicit AppendFile(std::string path);
  // Continues an existing file: cuts it back to its first valid_bytes bytes (a record boundary
  // recorded earlier with bytes()) and appends from there.
  AppendFile(std::string path, long long valid_bytes);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  // Writes one or more whole records.
  void append(std::string_view records);
  const std::string& path() const { return path_; }
  long long bytes() const { return committed_; }  // always a record boundary

 private:
  std::string path_;
  int fd_ = -1;
  long long committed_ = 0;  // bytes of the file known to end on a record boundary
};

}  // namespace granbox
