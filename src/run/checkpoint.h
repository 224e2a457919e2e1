#pragma once
// Checkpoint files: RUN_DIR/checkpoint.bin, written atomically. They hold what the run
// continues (its identity: the resolved scene, the packing's fingerprint, the engine and the
// build's byte format), the run loop's own state (end-condition clock, energy ledger, runaway
// margins), the state of every run observer (core/run_observer.h: drag accumulators, how much
// of each output file is valid, ...) and the engine's state (Engine::save_state).
// Format (layout 5, core/byte_codec.h): magic "GBCKPT5\n"; the identity (each string a u64
// length + bytes: scene text, u64 packing fingerprint, engine name, build format); the loop's
// fields in order; u64 observer count, per observer its name and bytes; u64 length + engine
// bytes; and last the u64 FNV-1a checksum of every byte before it, checked before anything is
// decoded. Earlier layouts (3, 4: no checksum, no identity) are refused: they cannot be
// verified.
#include <cstdint>
#include <string>
#include <vector>

#include "core/packing.h"
#include "core/scene.h"
#include "output/snapshot_io.h"
#include "run/runaway.h"

namespace granbox {

struct ObserverState {
  std::string name;   // RunObserver::name()
  std::string bytes;  // RunObserver::save_state()
};

// What a checkpoint continues; a resume refuses one whose identity differs from its run's.
struct CheckpointIdentity {
  std::string scene;          // the resolved scene (write_scene_toml), comment lines dropped
  std::uint64_t packing = 0;  // packing_fingerprint() of the run's packing
  std::string engine;         // Engine::name()
  std::string format;         // checkpoint_build_format() of the build that wrote it
  bool operator==(const CheckpointIdentity&) const = default;
};

// This build's byte format: layout, byte order and type sizes (the files are raw bytes).
std::string checkpoint_build_format();

struct RunLoopState {
  CheckpointIdentity identity;     // what the checkpoint continues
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
// Throws std::runtime_error naming source (and the byte where the reading broke) when the
// bytes are not a whole, undamaged checkpoint of this layout.
void decode_checkpoint(const std::string& bytes, const std::string& source, RunLoopState& loop,
                       std::string& engine_state);

// Why a resume of `saved` with the run's present identity `now` would not continue the same
// run: one sentence naming the scene keys that changed, the packing or the engine; "" when
// they agree. Scene keys a resume may change: run.duration (with --duration; longer only),
// run.threads (dem results do not depend on it), output.checkpoint_interval and the name.
std::string checkpoint_identity_mismatch(const CheckpointIdentity& saved,
                                         const CheckpointIdentity& now);

// The most bytes a checkpoint of this run can hold (a generous bound: the identity, the
// engine's state at up to kCheckpointBytesPerDisk a disk, and the drag series' 16 bytes an
// intruder and a sample over run.duration); a larger file is refused unread.
inline constexpr std::uint64_t kCheckpointBytesPerDisk = 4096;
std::uint64_t checkpoint_size_limit(const Scene& scene, const Packing& packing);

// The checkpoint file at `path` under the one reader rule (core/bounded_read.h), bounded by
// checkpoint_size_limit: InputError for a FIFO, a device, a file beyond the bound.
std::string read_checkpoint_file(const std::string& path, const Scene& scene,
                                 const Packing& packing);

// The fingerprint of a resolved scene's keys (comments, and the keys a resume may change,
// left out): two scenes a checkpoint could continue one another with have the same one.
std::uint64_t scene_fingerprint(const std::string& resolved_scene);

// scene_fingerprint of a scene as 16 lower-case hex digits: summary.json's and sweep.json's
// "scene_identity" (the report checks a case's run against its sweep with it).
std::string scene_identity_hex(const Scene& scene);

// The identity every snapshot of the run carries (output/snapshot_io.h).
SnapshotIdentity snapshot_identity(const CheckpointIdentity& id);

// Why a snapshot with identity `saved` is not one of the run with identity `now` (which
// parts differ: its scene, its packing, its engine, the build's byte format); "" when it is.
std::string snapshot_identity_mismatch(const SnapshotIdentity& saved, const SnapshotIdentity& now);

}  // namespace granbox
