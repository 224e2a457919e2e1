#pragma once
// Checkpoint files: RUN_DIR/checkpoint.bin, written atomically. They hold the run loop's own
// state (end-condition clock, energy ledger, runaway margins), the state of every run observer
// (core/run_observer.h: drag accumulators, how much of each output file is valid, ...) and
// the engine's state (Engine::save_state). Format: magic "GBCKPT4\n" ("GBCKPT3\n", without the
// margins, is still read), then the loop's fields in order, u64 observer count, per observer its
// name and bytes (each u64 length + bytes), then u64 length + engine bytes (core/byte_codec.h).
#include <cstdint>
#include <string>
#include <vector>

#include "app/runaway.h"

namespace granbox {

struct ObserverState {
  std::string name;   // RunObserver::name()
  std::string bytes;  // RunObserver::save_state()
};

struct RunLoopState {
  std::int64_t step = 0;           // engine steps at the checkpoint
  double time = 0.0;               // simulated time at the checkpoint, s
  double wall_time = 0.0;          // wall time spent before, s
  double stalled_since = -1.0;     // s
  EnergyLedger energy;             // energy given to the run (runaway check)
  double max_overlap_ratio = 0.0;  // runaway margins seen so far (summary.json)
  double max_energy_ratio = 0.0;
  std::vector<ObserverState> observers;  // in the run's observer order
};

std::string encode_checkpoint(const RunLoopState& loop, const std::string& engine_state);
// Throws std::runtime_error naming source when the bytes are not a whole checkpoint.
void decode_checkpoint(const std::string& bytes, const std::string& source, RunLoopState& loop,
                       std::string& engine_state);

}  // namespace granbox
