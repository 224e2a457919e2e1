#pragma once
// The lock of one case of a sweep directory, DIR/logs/<case>.lock (docs/sweep.md): the
// `granbox sweep-case` that runs the case holds it (flock, inherited by its run) and writes
// who it is into it, "granbox sweep-case PID HOST"; it empties the file again when it ends.
// A local sweep that finds a case locked by such a process (a cooperating sweep: another
// shell, or another machine on a shared disk) waits for it and reads how the case ended; a
// lock held by anything else is "running elsewhere", not waited for.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <string>

#include "core/bounded_read.h"

namespace granbox {

inline std::string this_host() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

// What a sweep-case writes into the lock it holds.
inline std::string lock_holder_line() {
  return "granbox sweep-case " + std::to_string(static_cast<long long>(getpid())) + " " +
         this_host() + "\n";
}

struct LockHolder {
  bool known = false;  // the lock file names a granbox sweep-case
  long long pid = 0;
  std::string host;
  // Whether that process may still be running: on this host, it exists; on another, the lock
  // is trusted.
  bool alive() const {
    if (!known) return false;
    if (host != this_host()) return true;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
  }
  std::string text() const { return "pid " + std::to_string(pid) + " on " + host; }
};

inline LockHolder read_lock_holder(const std::string& lock_path) {
  std::string head;
  try {  // the one reader rule: a FIFO or a device is no lock record (never waited on)
    head = InputFile(lock_path, "a case lock").read_prefix(kSmallFileLimit);
  } catch (const std::exception&) {
  }
  std::istringstream words(head.substr(0, head.find('\n')));
  std::string granbox, command;
  LockHolder h;
  h.known = static_cast<bool>(words >> granbox >> command >> h.pid >> h.host) &&
            granbox == "granbox" && command == "sweep-case" && h.pid > 0;
  return h;
}

// Whether some process holds the lock now (a shared lock is tried for a moment and released).
inline bool lock_is_held(const std::string& lock_path) {
  const int fd = ::open(lock_path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;  // no lock file: nobody holds it
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases the shared lock, if it was taken
  return held;
}

}  // namespace granbox
