#pragma once
// A movie written by an ffmpeg child process fed raw frames through a pipe (H.264, yuv420p).
// The frames go over already in yuv420p (I420, made here): half the bytes of RGB, and
// ffmpeg's own RGB conversion cost it about as much CPU as the encoding (bench/RESULTS.md).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "render/image.h"

namespace granbox::render {

// Full path of `name` found on $PATH and executable, or "" when there is none.
std::string find_executable(const std::string& name);

// `image` as I420 (planar Y, then U and V at half resolution in both directions), ITU-R BT.601
// limited range (Y 16-235, U and V 16-240), as ffmpeg's yuv420p of an RGB source; chroma from
// the mean of each 2x2 block. An odd width or height is padded to even with black (Y 16,
// U = V = 128), as the "pad" filter did before. `out` is resized to the I420 size.
void rgb_to_i420(const Image& image, std::vector<std::uint8_t>& out);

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
  std::vector<std::uint8_t> i420_;  // the frame being sent, reused
  int fd_ = -1;                     // write end of the pipe
  int pid_ = -1;                    // ffmpeg's process id
};

}  // namespace granbox::render
