#pragma once
// Checkpoint files: RUN_DIR/checkpoint.bin, written atomically. They hold the run loop's own
// state (sample accumulators, end-condition clocks, how much of each output file is valid)
// and the engine's state (Engine::save_state). Format: magic "GBCKPT2\n", then the fields of
// RunLoopState in order (little-endian), then u64 length + engine bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "app/runaway.h"

namespace granbox {

struct RunLoopState {
  std::int64_t step = 0;                         // engine steps at the checkpoint
  double time = 0.0;                             // simulated time at the checkpoint, s
  double wall_time = 0.0;                        // wall time spent before, s
  std::int64_t intruder_csv_bytes = 0;           // valid length of intruders.csv, bytes
  std::vector<double> drag_sum;                  // per intruder, since the last sample, N
  std::int64_t drag_steps = 0;                   // steps in drag_sum
  std::vector<std::vector<double>> drag_series;  // per intruder, interval means, N
  double stalled_since = -1.0;                   // s
  std::int32_t snapshots_written = 0;            // snapshot files so far
  EnergyLedger energy;                           // energy given to the run (runaway check)
};

std::string encode_checkpoint(const RunLoopState& loop, const std::string& engine_state);
// Throws std::runtime_error naming source when the bytes are not a whole checkpoint.
void decode_checkpoint(const std::string& bytes, const std::string& source, RunLoopState& loop,
                       std::string& engine_state);

}  // namespace granbox
