#pragma once
// A movie written by an ffmpeg child process fed raw RGB frames through a pipe (H.264, yuv420p).
#include <filesystem>
#include <string>

#include "render/image.h"

namespace granbox::render {

// Full path of `name` found on $PATH and executable, or "" when there is none.
std::string find_executable(const std::string& name);

class FfmpegPipe {
 public:
  // Starts ffmpeg; throws std::runtime_error when ffmpeg is missing or cannot start.
  FfmpegPipe(const std::filesystem::path& movie, int width, int height, double fps);
  ~FfmpegPipe();
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  // Sends one frame (same size as given to the constructor); throws when ffmpeg has gone.
  void write(const Image& frame);
  // Closes the pipe and waits for ffmpeg; throws when it failed. Idempotent.
  void close();

 private:
  std::filesystem::path movie_;
  int width_, height_;
  int fd_ = -1;   // write end of the pipe
  int pid_ = -1;  // ffmpeg's process id
};

}  // namespace granbox::render
