#pragma once
// Writes frames off the caller's thread: submit() hands an Image to a worker that encodes it as
// PNG (and/or pipes it to ffmpeg for a movie), so a simulation does not wait for the encoder.
// At most `queue_capacity` frames wait; beyond that submit() blocks (no frame is dropped).
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"

namespace granbox::render {

class FfmpegPipe;

struct FrameSinkOptions {
  std::filesystem::path directory = "frames";  // PNG files go here (created if missing)
  std::string prefix = "frame_";               // file name: prefix + 6-digit index + ".png"
  bool png = true;                             // write PNG files
  std::filesystem::path movie{};               // empty: no movie; else an mp4 made by ffmpeg
  double movie_fps = 10.0;                     // movie frame rate, frames per second
  int zlib_level = 0;                          // PNG: 0 run-length coder (fastest), 1-9 libdeflate
  std::size_t queue_capacity = 3;              // frames waiting before submit() blocks
  std::function<void(const std::string&)> warn{};  // gets warnings; unset: printed to stderr
};

struct FrameSinkStats {
  int frames = 0;         // frames completed
  double encode_ms = 0;   // total PNG encoding time, ms
  double write_ms = 0;    // total file writing time, ms
  double movie_ms = 0;    // total time piping frames to ffmpeg, ms
  double blocked_ms = 0;  // total time submit() waited for a free queue slot, ms
};

class FrameSink {
 public:
  // Checks that the directory can be written (std::runtime_error otherwise). When a movie is
  // asked for but ffmpeg is missing, warns once and writes PNG frames instead.
  explicit FrameSink(FrameSinkOptions options);
  ~FrameSink();  // finishes; errors go to warn
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Queues the next frame; rethrows an error the worker met with an earlier frame.
  void submit(Image image);
  // An image whose pixels the worker is done with (empty when none is free yet), to render
  // the next frame into: a 1080p frame is 6 MB, and a fresh one per frame costs its page
  // faults and zeroing (bench/RESULTS.md). Its size and pixels are whatever it last held.
  Image take_buffer();
  // Writes everything queued, closes the movie, joins the worker; rethrows worker errors.
  void finish();

  bool movie_enabled() const { return movie_enabled_; }
  std::filesystem::path frame_path(int index) const;
  FrameSinkStats stats() const;

 private:
  void run_worker();
  void write_frame(const Image& image, int index);
  void warn(const std::string& message) const;

  FrameSinkOptions options_;
  bool movie_enabled_ = false;
  std::unique_ptr<FfmpegPipe> movie_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Image> queue_;
  std::vector<Image> free_;  // written frames, handed back by take_buffer()
  int submitted_ = 0;
  bool closing_ = false;
  bool finished_ = false;
  std::exception_ptr error_;
  FrameSinkStats stats_;
  std::thread worker_;
};

}  // namespace granbox::render
