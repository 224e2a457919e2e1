#pragma once
// Which samples of a run become frames: one every `every` simulated seconds, at the first
// sample at or after each multiple of `every` (a sample that skips several multiples gives one
// frame, never a burst).
namespace granbox::render {

class FrameSchedule {
 public:
  // every_s > 0, s; first_s: time of the first frame, s. Throws std::invalid_argument.
  explicit FrameSchedule(double every_s, double first_s = 0.0);
  // Call once per sample, with non-decreasing times (s); true when this sample is a frame.
  bool due(double time_s);
  double next_time() const { return next_; }  // s

 private:
  double every_;  // s
  double first_;  // s
  double next_;   // s
};

}  // namespace granbox::render
