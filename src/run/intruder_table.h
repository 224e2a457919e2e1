#pragma once
// The run observer that writes RUN_DIR/intruders.csv: at every sample one row per intruder
//   t_s,id,x_m,y_m,vx_m_s,vy_m_s,omega_rad_s,Fx_N,Fy_N,Fdrive_x_N,drag_N,drag_mean_N
// (Fx, Fy: force of grains, walls and plate; drag_N and drag_mean_N, the mean over the steps
// since the previous sample, from the run's DragMeasure). Rows are flushed at every sample; a
// checkpoint records the valid length and the checksum of those bytes, and a resume cuts the
// file back to it after checking that they are still what was written.
#include <memory>
#include <string>

#include "core/run_observer.h"
#include "measure/drag_measure.h"
#include "output/run_output.h"

namespace granbox {

class IntruderTable : public RunObserver {
 public:
  // drag: the run's drag measure, called before this observer at each sample.
  IntruderTable(std::string path, const DragMeasure& drag);

  std::string name() const override { return "intruders_csv"; }
  void on_sample(const SampleView& sample) override;
  void on_end(nlohmann::json& summary) override;          // flushes
  std::string save_state() override;                      // flushes; the valid length
  void restore_state(const std::string& bytes) override;  // throws when check_saved does
  // Why the checkpoint state `bytes` cannot continue the file at `path` (cut short, or its
  // rows changed since); "" when it can.
  static std::string check_saved(const std::string& path, const std::string& bytes);

 private:
  std::string path_;
  const DragMeasure& drag_;
  std::unique_ptr<CsvWriter> csv_;
};

}  // namespace granbox
