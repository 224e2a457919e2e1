#pragma once
// The stepping loop of one run: engine steps, samples, end conditions, checkpoints, outputs,
// summary. A run is either new (RunLoop::start) or continues a checkpoint (RunLoop::resume).
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "app/checkpoint.h"
#include "app/frames.h"
#include "app/runaway.h"
#include "core/packing.h"
#include "core/scene.h"
#include "engines/engine.h"
#include "measure/measures.h"
#include "output/lammps_dump.h"
#include "output/run_output.h"
#include "output/vtk_dump.h"

namespace granbox {

struct RunOutcome {
  int exit_code = 0;    // 0 completed, 1 failed, 128+signal interrupted
  std::string status;   // "completed", "interrupted", "failed"
  std::string reason;   // why it ended: "duration", "far_wall", "stalled", "signal", error text
  std::string message;  // one human-readable line
};

class RunLoop {
 public:
  // signal: set asynchronously to a signal number to stop the run cleanly (may be null).
  RunLoop(const Scene& scene, const Packing& packing, std::string out_dir, bool quiet,
          const std::atomic<int>* signal);
  ~RunLoop();
  // Continue from RUN_DIR/checkpoint.bin instead of starting at t = 0 (before run()).
  void resume_from_checkpoint();
  RunOutcome run();

 private:
  void sample(bool write_contacts);
  void accumulate_step();
  void check_runaway(const Snapshot& snapshot);
  std::string check_end_conditions();
  void write_checkpoint();
  void progress_line(bool final_line);
  void write_summary(const RunOutcome& outcome);
  double wall_time() const;

  const Scene& scene_;
  const Packing& packing_;
  std::string out_dir_;
  bool quiet_;
  const std::atomic<int>* signal_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<CsvWriter> intruder_csv_;
  bool resumed_ = false;

  std::int64_t total_steps_ = 0;       // steps for the full duration
  std::int64_t sample_every_ = 1;      // steps between samples
  std::int64_t contacts_every_ = 1;    // steps between contact snapshot files
  std::int64_t checkpoint_every_ = 0;  // steps between checkpoints (0: none)
  std::int64_t check_every_ = 1;       // steps between runaway checks of the bodies
  std::vector<BodyState> intruders_;   // scratch, refreshed every step
  Snapshot snapshot_;                  // the latest sample
  Snapshot check_snapshot_;            // bodies only, for the runaway check between samples
  double max_overlap_ratio_ = 0.0;     // largest overlap / smaller radius seen at samples
  double max_energy_ratio_ = 0.0;      // largest kinetic energy / energy supplied seen
                                       // (both since this process started)
  RunawayLimits runaway_limits_;
  RunLoopState state_;           // everything a checkpoint must carry besides the engine
  double wall_start_ = 0.0;      // s
  double last_progress_ = 0.0;   // wall time of the last progress line, s
  std::int64_t first_step_ = 0;  // engine steps when this process started stepping
  std::string checkpoint_note_;  // why checkpoints are not written, if they are not
  std::unique_ptr<MeasureObserver> measures_;  // every measurement, fed at each sample
  std::string measures_note_;                  // how the measures were assembled, if not plainly
  std::unique_ptr<FrameRecorder> frames_;      // movie frames (null: none asked for, or disabled)
  std::string frames_note_;                    // why frames stopped or never started, if they did
  std::int64_t dumps_every_ = 0;               // steps between viewer dumps (0: none)
  std::unique_ptr<LammpsDumpWriter> lammps_dump_;
  std::unique_ptr<VtkDumpWriter> vtk_dump_;
  void record_frame();
  void finish_frames();
};

}  // namespace granbox
