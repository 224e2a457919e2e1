#pragma once
// The stepping loop of one run: engine steps, samples, end conditions, outputs, summary.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/packing.h"
#include "core/scene.h"
#include "app/runaway.h"
#include "engines/engine.h"
#include "output/run_output.h"

namespace granbox {

struct RunOutcome {
  int exit_code = 0;     // 0 completed, 1 failed, 130/143 interrupted
  std::string status;    // "completed", "interrupted", "failed"
  std::string reason;    // why it ended: "duration", "far_wall", "stalled", "signal", error text
  std::string message;   // one human-readable line
};

class RunLoop {
 public:
  // signal: set asynchronously to a signal number to stop the run cleanly (may be null).
  RunLoop(const Scene& scene, const Packing& packing, std::string out_dir, bool quiet,
          const std::atomic<int>* signal);
  ~RunLoop();
  RunOutcome run();

 private:
  // Takes a snapshot (with contacts), writes the time-series rows, checks for a runaway;
  // the snapshot file is written when write_contacts.
  void sample(bool write_contacts);
  void accumulate_step();
  std::string check_end_conditions();
  void progress_line(bool final_line);
  void write_summary(const RunOutcome& outcome);

  const Scene& scene_;
  const Packing& packing_;
  std::string out_dir_;
  bool quiet_;
  const std::atomic<int>* signal_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<CsvWriter> intruder_csv_;

  std::int64_t total_steps_ = 0;       // steps for the full duration
  std::int64_t sample_every_ = 1;      // steps between samples
  std::int64_t contacts_every_ = 1;    // steps between contact snapshots
  std::vector<BodyState> intruders_;   // scratch, refreshed every step
  Snapshot snapshot_;                  // the latest sample
  RunawayLimits runaway_limits_;
  std::vector<double> drag_sum_;       // per intruder, since the last sample, N
  std::int64_t drag_steps_ = 0;        // steps accumulated in drag_sum_
  std::vector<std::vector<double>> drag_series_;  // per intruder, interval means after skip, N
  double stalled_since_ = -1.0;        // time all intruders went below stall_speed, s
  double wall_start_ = 0.0;            // s
  double last_progress_ = 0.0;         // wall time of the last progress line, s
  int snapshots_written_ = 0;
};

}  // namespace granbox
