#include "render/ffmpeg_pipe.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace granbox::render {
namespace {

// write() that reports a closed pipe as EPIPE instead of killing the process with SIGPIPE:
// SIGPIPE is blocked on this thread for the call and a pending one is consumed afterwards.
bool write_all(int fd, const std::uint8_t* data, std::size_t size) {
  sigset_t pipe_signal, previous;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &previous);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  if (!ok && errno == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

int even(int n) { return n + (n & 1); }  // n rounded up to even

}  // namespace

// BT.601 limited range in 8-bit fixed point (the coefficients x 256 of the standard's
// Y = 16 + 219 (0.299 R + 0.587 G + 0.114 B) / 255 and the colour differences).
namespace {

std::uint8_t luma_of(const std::uint8_t* p) {
  return static_cast<std::uint8_t>(((66 * p[0] + 129 * p[1] + 25 * p[2] + 128) >> 8) + 16);
}

// The chroma of a 2x2 block from the sums of its four pixels (padding pixels count as black).
void put_chroma(int r, int g, int b, std::uint8_t* u, std::uint8_t* v) {
  r = (r + 2) >> 2, g = (g + 2) >> 2, b = (b + 2) >> 2;  // mean of four, rounded
  *u = static_cast<std::uint8_t>(((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128);
  *v = static_cast<std::uint8_t>(((112 * r - 94 * g - 18 * b + 128) >> 8) + 128);
}

}  // namespace

// One pass over each pair of rows: both rows' luma and their chroma from the same loads.
void rgb_to_i420(const Image& image, std::vector<std::uint8_t>& out) {
  const int w = image.width, h = image.height;
  const int W = even(w), H = even(h);
  const std::size_t luma = static_cast<std::size_t>(W) * H;
  const std::size_t chroma = luma / 4;
  out.resize(luma + 2 * chroma);
  std::uint8_t* const Y = out.data();
  std::uint8_t* const U = Y + luma;
  std::uint8_t* const V = U + chroma;
  const std::uint8_t* const rgb = image.rgb.data();
  const int pairs = w / 2;  // 2x2 blocks without a padding column
  for (int cy = 0; cy < H / 2; ++cy) {
    const int y0 = 2 * cy;
    const bool pad_row = y0 + 1 >= h;  // the block's second row is padding (black)
    const std::uint8_t* p0 = rgb + static_cast<std::size_t>(y0) * w * 3;
    const std::uint8_t* p1 = pad_row ? p0 : p0 + static_cast<std::size_t>(w) * 3;
    std::uint8_t* y_row0 = Y + static_cast<std::size_t>(y0) * W;
    std::uint8_t* y_row1 = y_row0 + W;
    std::uint8_t* u = U + static_cast<std::size_t>(cy) * (W / 2);
    std::uint8_t* v = V + static_cast<std::size_t>(cy) * (W / 2);
    if (pad_row) {
      std::memset(y_row1, 16, W);
      for (int cx = 0; cx < pairs; ++cx) {
        const std::uint8_t* a = p0 + 6 * cx;
        y_row0[2 * cx] = luma_of(a);
        y_row0[2 * cx + 1] = luma_of(a + 3);
        put_chroma(a[0] + a[3], a[1] + a[4], a[2] + a[5], u + cx, v + cx);
      }
    } else {
      for (int cx = 0; cx < pairs; ++cx) {
        const std::uint8_t* a = p0 + 6 * cx;
        const std::uint8_t* b = p1 + 6 * cx;
        y_row0[2 * cx] = luma_of(a);
        y_row0[2 * cx + 1] = luma_of(a + 3);
        y_row1[2 * cx] = luma_of(b);
        y_row1[2 * cx + 1] = luma_of(b + 3);
        put_chroma(a[0] + a[3] + b[0] + b[3], a[1] + a[4] + b[1] + b[4], a[2] + a[5] + b[2] + b[5],
                   u + cx, v + cx);
      }
    }
    if (W > w) {  // odd width: the last block's second column is padding
      const std::uint8_t* a = p0 + 3 * (w - 1);
      const std::uint8_t* b = p1 + 3 * (w - 1);
      y_row0[w - 1] = luma_of(a);
      y_row0[w] = 16;
      if (pad_row) {
        put_chroma(a[0], a[1], a[2], u + pairs, v + pairs);
      } else {
        y_row1[w - 1] = luma_of(b);
        y_row1[w] = 16;
        put_chroma(a[0] + b[0], a[1] + b[1], a[2] + b[2], u + pairs, v + pairs);
      }
    }
  }
}

std::string find_executable(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

FfmpegPipe::FfmpegPipe(const std::filesystem::path& movie, int width, int height, double fps)
    : movie_(movie), width_(width), height_(height) {
  const std::string ffmpeg = find_executable("ffmpeg");
  if (ffmpeg.empty())
    throw std::runtime_error("ffmpeg not found on PATH: no movie " + movie.string() +
                             " (install ffmpeg, e.g. apt-get install ffmpeg)");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe to ffmpeg: ") +
                             std::strerror(errno));
  const std::string size = std::to_string(even(width)) + "x" + std::to_string(even(height));
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {"ffmpeg",  "-hide_banner", "-loglevel", "error",    "-y",
                                   "-f",      "rawvideo",     "-pix_fmt",  "yuv420p",  "-s",
                                   size,      "-r",           rate,        "-i",       "-",
                                   "-c:v",    "libx264",      "-preset",   "veryfast", "-pix_fmt",
                                   "yuv420p", movie.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (error != 0) {
    ::close(fds[1]);
    throw std::runtime_error("cannot start " + ffmpeg + ": " + std::strerror(error));
  }
  fd_ = fds[1];
  pid_ = pid;
  // A 1 MB pipe (Linux's default limit for a user; the default is 64 KB): a 1080p frame of
  // 6 MB then goes over in 6 turns between this writer and ffmpeg's reader instead of ~95.
  // Where the system allows less, the default size stays; nothing else changes.
  (void)::fcntl(fd_, F_SETPIPE_SZ, 1 << 20);
}

FfmpegPipe::~FfmpegPipe() {
  try {
    close();
  } catch (...) {
    // destructors do not throw; close() explicitly to see the error
  }
}

void FfmpegPipe::write(const Image& frame) {
  if (fd_ < 0) throw std::runtime_error("movie " + movie_.string() + " is already closed");
  if (frame.width != width_ || frame.height != height_)
    throw std::runtime_error("movie frames must all have the same size");
  rgb_to_i420(frame, i420_);
  if (!write_all(fd_, i420_.data(), i420_.size()))
    throw std::runtime_error("ffmpeg stopped accepting frames for " + movie_.string() + ": " +
                             std::strerror(errno));
}

void FfmpegPipe::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (pid_ < 0) return;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("ffmpeg failed to write " + movie_.string() + " (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
}

}  // namespace granbox::render
