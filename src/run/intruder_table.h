#pragma once
// The run observer that writes RUN_DIR/intruders.csv: at every sample one row per intruder
//   t_s,id,x_m,y_m,vx_m_s,vy_m_s,omega_rad_s,Fx_N,Fy_N,Fdrive_x_N,drag_N,drag_mean_N
// (Fx, Fy: force of grains, walls and plate; drag_N and drag_mean_N, the mean over the steps
// since the previous sample, from the run's DragMeasure). Rows are flushed at every sample and
// a resume continues the file (resumable_csv.h).
#include <memory>
#include <string>

#include "core/run_observer.h"
#include "measure/drag_measure.h"
#include "run/resumable_csv.h"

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

 private:
  const DragMeasure& drag_;
  ResumableCsv csv_;
};

}  // namespace granbox
