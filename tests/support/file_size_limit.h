#pragma once
// A full disk, for tests: while a FileSizeLimit lives, every write that would make a file of
// this process longer than `bytes` fails (EFBIG, RLIMIT_FSIZE; SIGXFSZ ignored), as writes to
// a full disk fail. Needs no privileges and no special file system.
#include <sys/resource.h>

#include <csignal>

namespace granbox::test {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*previous_handler_)(int) = nullptr;
};

}  // namespace granbox::test
