#pragma once
// The drag of a run, measured in one place: every step's drag (drag.h intruder_drag) is
// summed per intruder; each sample closes an interval and its mean enters the time average
// when the interval starts at or after run.drag_skip. summary.json's intruder[].drag_mean_N
// (the mean of the interval means, standard error by blocking over the intervals) and
// drag_mean_over_intruders_N come from here, and so does the drag line printed at the end of
// a run. docs/measurements.md, "Drag".
#include <cstdint>
#include <string>
#include <vector>

#include "core/run_observer.h"
#include "core/scene.h"

namespace granbox {

class DragMeasure : public RunObserver {
 public:
  // intruders: how many; drag_skip: start of the averaging window, s.
  DragMeasure(const DrivingSpec& driving, int intruders, double drag_skip);

  std::string name() const override { return "drag"; }
  void on_step(const StepView& step) override;
  // Closes the interval: interval_means() and drags() then hold this sample's values.
  void on_sample(const SampleView& sample) override;
  // intruder[k].drag_mean_N / drag_stderr_N / drag_stderr_converged / samples (the entries of
  // summary["intruder"] are created when missing), drag_mean_over_intruders_N (+ stderr),
  // drag_window_start_s.
  void on_end(nlohmann::json& summary) override;
  std::string end_text() const override;
  std::string save_state() override;
  void restore_state(const std::string& bytes) override;

  // Per intruder at the last sample: the instantaneous drag and the mean over the steps of
  // the interval it closed (the instantaneous drag when no step was taken), N.
  const std::vector<double>& drags() const { return drag_; }
  const std::vector<double>& interval_means() const { return interval_mean_; }
  // The mean over the intruders of the interval means, each interval in the window.
  std::vector<double> group_series() const;

 private:
  DrivingSpec driving_;
  double drag_skip_ = 0.0;                    // s
  std::vector<double> drag_sum_;              // per intruder, since the last sample, N
  std::int64_t drag_steps_ = 0;               // steps in drag_sum_
  std::vector<std::vector<double>> series_;   // per intruder, interval means in the window, N
  std::vector<double> drag_, interval_mean_;  // at the last sample, N
};

}  // namespace granbox
