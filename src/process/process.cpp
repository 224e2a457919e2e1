#include "process/process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace granbox {

std::string self_executable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "granbox";
  std::string path = self.string();
  const std::string deleted = " (deleted)";
  if (path.size() > deleted.size() &&
      path.compare(path.size() - deleted.size(), deleted.size(), deleted) == 0)
    path.resize(path.size() - deleted.size());
  return path;
}

const char* self_exec_file() {
  static const std::string file =
      access("/proc/self/exe", X_OK) == 0 ? std::string("/proc/self/exe") : self_executable();
  return file.c_str();
}

std::atomic<int>& stop_signal() {
  static std::atomic<int> signal{0};
  return signal;
}

namespace {
void record_stop_signal(int sig) { stop_signal().store(sig); }
}  // namespace

void catch_stop_signals() {
  struct sigaction sa = {};
  sa.sa_handler = record_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

pid_t spawn(const std::string& file, const std::vector<std::string>& argv,
            const ChildOutput& output) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  switch (output.kind) {
    case ChildOutput::Kind::inherit:
      break;
    case ChildOutput::Kind::file:
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.path.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
      break;
    case ChildOutput::Kind::fd:
      posix_spawn_file_actions_adddup2(&actions, output.fd, STDOUT_FILENO);
      posix_spawn_file_actions_adddup2(&actions, output.fd, STDERR_FILENO);
      break;
    case ChildOutput::Kind::discard:
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
      posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
      break;
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, file.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw std::runtime_error("cannot start " + (argv.empty() ? file : argv[0]) + ": " +
                             std::strerror(rc));
  return pid;
}

int exit_code(int status) {
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
}

int wait_child(pid_t pid, bool forward) {
  bool forwarded = false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    if (forward && !forwarded && stop_signal().load()) {
      kill(pid, stop_signal().load());
      forwarded = true;
    }
  }
  return exit_code(status);
}

}  // namespace granbox
