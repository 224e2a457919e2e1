#include "render/frame_sink.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "render/ffmpeg_pipe.h"
#include "render/png.h"

namespace granbox::render {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void require_writable_directory(const std::filesystem::path& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  const std::filesystem::path probe = directory / ".granbox_write_probe";
  std::ofstream out(probe);
  if (ec || !out)
    throw std::runtime_error("cannot write frames to " + directory.string() +
                             (ec ? ": " + ec.message() : std::string()) +
                             " (choose a writable frames directory or fix its permissions)");
  out.close();
  std::filesystem::remove(probe, ec);
}

}  // namespace

FrameSink::FrameSink(FrameSinkOptions options) : options_(std::move(options)) {
  if (options_.queue_capacity == 0) options_.queue_capacity = 1;
  if (!options_.movie.empty()) {
    if (find_executable("ffmpeg").empty()) {
      warn("ffmpeg not found on PATH: no movie " + options_.movie.string() +
           "; writing PNG frames to " + options_.directory.string() +
           " instead (install ffmpeg, or assemble them later with: ffmpeg -framerate " +
           std::to_string(static_cast<int>(options_.movie_fps)) + " -i " +
           (options_.directory / (options_.prefix + "%06d.png")).string() +
           " -c:v libx264 -pix_fmt yuv420p " + options_.movie.string() + ")");
      options_.png = true;
    } else {
      movie_enabled_ = true;
      const auto parent = options_.movie.parent_path();
      if (!parent.empty()) require_writable_directory(parent);
    }
  }
  if (options_.png) require_writable_directory(options_.directory);
  worker_ = std::thread([this] { run_worker(); });
}

FrameSink::~FrameSink() {
  try {
    finish();
  } catch (const std::exception& e) {
    warn(std::string("frames: ") + e.what());
  }
}

std::filesystem::path FrameSink::frame_path(int index) const {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", index);
  return options_.directory / (options_.prefix + name);
}

void FrameSink::warn(const std::string& message) const {
  if (options_.warn)
    options_.warn(message);
  else
    std::cerr << "granbox: warning: " << message << "\n";
}

void FrameSink::submit(Image image) {
  const auto start = Clock::now();
  std::unique_lock lock(mutex_);
  if (closing_) throw std::logic_error("FrameSink::submit after finish");
  changed_.wait(lock, [&] { return queue_.size() < options_.queue_capacity || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(image));
  stats_.blocked_ms += ms_since(start);
  changed_.notify_all();
}

Image FrameSink::take_buffer() {
  std::lock_guard lock(mutex_);
  if (free_.empty()) return Image();
  Image image = std::move(free_.back());
  free_.pop_back();
  return image;
}

void FrameSink::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    closing_ = true;
    finished_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (movie_) {
    try {
      movie_->close();
    } catch (...) {
      if (!error_) error_ = std::current_exception();
    }
  }
  if (error_) std::rethrow_exception(error_);
}

FrameSinkStats FrameSink::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void FrameSink::run_worker() {
  for (;;) {
    Image image;
    int index = 0;
    bool failed = false;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      image = std::move(queue_.front());
      queue_.pop_front();
      index = submitted_++;
      failed = static_cast<bool>(error_);
    }
    changed_.notify_all();
    try {
      if (!failed) write_frame(image, index);
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      changed_.notify_all();
    }
    std::lock_guard lock(mutex_);
    if (free_.size() < options_.queue_capacity + 1) free_.push_back(std::move(image));
  }
}

void FrameSink::write_frame(const Image& image, int index) {
  if (options_.png) {
    auto start = Clock::now();
    const std::vector<std::uint8_t> bytes = encode_png(image, options_.zlib_level);
    const double encode_ms = ms_since(start);
    start = Clock::now();
    write_bytes_atomic(frame_path(index), bytes);
    std::lock_guard lock(mutex_);
    stats_.encode_ms += encode_ms;
    stats_.write_ms += ms_since(start);
  }
  if (movie_enabled_) {
    const auto start = Clock::now();
    if (!movie_)
      movie_ = std::make_unique<FfmpegPipe>(options_.movie, image.width, image.height,
                                            options_.movie_fps);
    movie_->write(image);
    std::lock_guard lock(mutex_);
    stats_.movie_ms += ms_since(start);
  }
  std::lock_guard lock(mutex_);
  ++stats_.frames;
}

}  // namespace granbox::render
