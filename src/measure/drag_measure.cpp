#include "measure/drag_measure.h"

#include <cstdio>

#include "core/byte_codec.h"
#include "measure/drag.h"
#include "measure/statistics.h"

namespace granbox {

DragMeasure::DragMeasure(const DrivingSpec& driving, int intruders, double drag_skip)
    : driving_(driving),
      drag_skip_(drag_skip),
      drag_sum_(static_cast<std::size_t>(intruders), 0.0),
      series_(static_cast<std::size_t>(intruders)),
      drag_(static_cast<std::size_t>(intruders), 0.0),
      interval_mean_(static_cast<std::size_t>(intruders), 0.0) {}

void DragMeasure::on_step(const StepView& step) {
  const std::vector<BodyState>& intruders = *step.intruders;
  for (std::size_t k = 0; k < intruders.size() && k < drag_sum_.size(); ++k)
    drag_sum_[k] += intruder_drag(intruders[k], driving_);
  ++drag_steps_;
}

void DragMeasure::on_sample(const SampleView& sample) {
  const std::vector<BodyState>& intruders = *sample.intruders;
  const double steps = static_cast<double>(drag_steps_);
  // The interval this sample closes starts `steps` steps earlier.
  const double interval_start = sample.time - steps * sample.dt;
  for (std::size_t k = 0; k < intruders.size() && k < drag_sum_.size(); ++k) {
    drag_[k] = intruder_drag(intruders[k], driving_);
    interval_mean_[k] = drag_steps_ > 0 ? drag_sum_[k] / steps : drag_[k];
    // Interval means over the window after the start-up transient enter the time average.
    if (drag_steps_ > 0 && interval_start >= drag_skip_ - 1e-12)
      series_[k].push_back(interval_mean_[k]);
    drag_sum_[k] = 0.0;
  }
  drag_steps_ = 0;
}

std::vector<double> DragMeasure::group_series() const {
  std::vector<double> group;
  if (series_.empty()) return group;
  for (std::size_t i = 0; i < series_[0].size(); ++i) {
    double sum = 0.0;
    for (const auto& s : series_) sum += s[i];
    group.push_back(sum / static_cast<double>(series_.size()));
  }
  return group;
}

void DragMeasure::on_end(nlohmann::json& summary) {
  nlohmann::json& per_intruder = summary["intruder"];
  if (!per_intruder.is_array()) per_intruder = nlohmann::json::array();
  for (std::size_t k = 0; k < series_.size(); ++k) {
    if (per_intruder.size() <= k) per_intruder.push_back(nlohmann::json::object());
    const BlockingResult m = blocking_standard_error(series_[k]);
    nlohmann::json& entry = per_intruder[k];
    entry["drag_mean_N"] = m.mean;
    entry["drag_stderr_N"] = m.standard_error;
    entry["drag_stderr_converged"] = m.plateau_found;
    entry["samples"] = series_[k].size();
  }
  // Mean over intruders of the per-interval group mean, with its own blocked error.
  const BlockingResult g = blocking_standard_error(group_series());
  summary["drag_mean_over_intruders_N"] = g.mean;
  summary["drag_mean_over_intruders_stderr_N"] = g.standard_error;
  summary["drag_window_start_s"] = drag_skip_;
}

std::string DragMeasure::end_text() const {
  const std::vector<double> group = group_series();
  const BlockingResult g = blocking_standard_error(group);
  char line[200];
  std::snprintf(line, sizeof(line),
                "drag (mean over intruders): %.4g +- %.2g N (%zu sample intervals after %g s)\n",
                g.mean, g.standard_error, group.size(), drag_skip_);
  return line;
}

std::string DragMeasure::save_state() {
  ByteWriter out;
  out.vector(drag_sum_);
  out.value(drag_steps_);
  out.value<std::uint64_t>(series_.size());
  for (const auto& s : series_) out.vector(s);
  return out.take();
}

void DragMeasure::restore_state(const std::string& bytes) {
  ByteReader r(bytes, "checkpoint: the drag measure's state is truncated");
  std::vector<double> sum;
  r.vector(sum);
  drag_steps_ = r.value<std::int64_t>();
  const auto n = r.value<std::uint64_t>();
  if (sum.size() != drag_sum_.size() || n != series_.size())
    throw std::runtime_error("checkpoint: the drag measure's state has another intruder count");
  drag_sum_ = std::move(sum);
  for (auto& s : series_) r.vector(s);
  if (!r.done()) throw std::runtime_error("checkpoint: the drag measure's state is corrupt");
}

}  // namespace granbox
