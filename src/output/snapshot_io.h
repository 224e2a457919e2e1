#pragma once
// Snapshot files: the whole state at one instant (bodies and contacts), binary, lossless.
// A run writes them to RUN_DIR/snapshots/snap_<step, 9 digits>.gbs; `granbox analyze` and
// `granbox render` read them back. Format (little-endian, version 1):
//   8 bytes magic "GBSNAP1\n"
//   f64 time_s, i64 step, i32 intruder_count, i32 body_count, i32 contact_count
//   per body:    i32 id, i32 kind (0 small, 1 large, 2 intruder), then 17 f64:
//                radius mass inertia x y angle vx vy omega
//                contact_fx contact_fy basal_fx basal_fy contact_torque basal_torque
//                drive_fx drive_fy
//   per contact: i32 i, i32 j, then 7 f64: px py nx ny normal_force tangential_force overlap
#include <cstdint>
#include <string>
#include <vector>

#include "core/snapshot.h"

namespace granbox {

// Serialises a snapshot (format above).
std::string encode_snapshot(const Snapshot& snapshot);
// Parses encode_snapshot's output; throws std::runtime_error naming `source` when malformed.
Snapshot decode_snapshot(const std::string& bytes, const std::string& source);

// Writes atomically (write_file_atomic). Throws std::runtime_error on I/O failure.
void write_snapshot_file(const Snapshot& snapshot, const std::string& path);
Snapshot read_snapshot_file(const std::string& path);

// "snap_000012345.gbs" for step 12345.
std::string snapshot_file_name(std::int64_t step);

// The snapshot files of a run directory, sorted by step.
std::vector<std::string> list_snapshot_files(const std::string& run_dir);

}  // namespace granbox
