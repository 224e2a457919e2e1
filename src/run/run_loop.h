#pragma once
// The stepping loop of one run: engine steps, samples, end conditions, signals, checkpoints,
// the runaway check and the summary; every output and measurement is a run observer
// (core/run_observer.h) that the loop calls. A run is either new or continues a checkpoint
// (RunLoop::resume_from_checkpoint).
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/packing.h"
#include "core/run_observer.h"
#include "core/scene.h"
#include "engines/engine.h"
#include "run/checkpoint.h"
#include "run/runaway.h"

namespace granbox {

struct RunOutcome {
  int exit_code = 0;    // 0 completed, 1 failed, 128+signal interrupted
  std::string status;   // "completed", "interrupted", "failed"
  std::string reason;   // why it ended: "duration", "far_wall", "stalled", "signal", error text
  std::string message;  // one human-readable line
};

// The identity of a run of scene on packing (what its checkpoints record and a resume checks).
CheckpointIdentity run_identity(const Scene& scene, const Packing& packing);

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
  void sample(bool save_contacts);
  void step_observers();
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
  RunLoopState state_;                  // the loop's own checkpoint state (observers keep theirs)
  double wall_start_ = 0.0;             // s
  double last_progress_ = 0.0;          // wall time of the last progress line, s
  std::int64_t first_step_ = 0;         // engine steps when this process started stepping
  std::string checkpoint_note_;         // why checkpoints are not written, if they are not
  double last_checkpoint_time_ = -1.0;  // simulated time of the newest checkpoint.bin, s
  // Everything that consumes the run, called in this order (core/run_observer.h): the drag
  // measure, snapshot files, intruders.csv, the sample measures, frames, viewer dumps.
  std::vector<std::unique_ptr<RunObserver>> observers_;
};

}  // namespace granbox
