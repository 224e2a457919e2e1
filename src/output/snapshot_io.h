#pragma once
// Snapshot files: the whole state at one instant (bodies and contacts), binary, lossless.
// A run writes them to RUN_DIR/snapshots/snap_<step, 9 digits>.gbs; `granbox analyze` and
// `granbox render` read them back. Format (little-endian, layout 3):
//   8 bytes magic "GBSNAP3\n"
//   the run's identity (SnapshotIdentity): u64 scene, u64 packing, 16 bytes engine name
//   (zero-padded), u64 build format
//   f64 time_s, i64 step, i32 intruder_count, i32 body_count, i32 contact_count
//   per body:    i32 id, i32 kind (0 small, 1 large, 2 intruder), then 17 f64:
//                radius mass inertia x y angle vx vy omega
//                contact_fx contact_fy basal_fx basal_fy contact_torque basal_torque
//                drive_fx drive_fy
//   per contact: i32 i, i32 j, then 7 f64: px py nx ny normal_force tangential_force overlap
//   u64 FNV-1a checksum of every byte before it (core/byte_codec.h seal)
// Layout 2 ("GBSNAP2\n") is the same without the identity, layout 1 without the checksum
// either: both are still read (SnapshotHeader::has_identity false).
// Every read is bounded (core/bounded_read.h): the header is read first, and the file must be
// exactly the size its counts give, with at most kMaxSnapshotContactsPerBody contacts a body.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/snapshot.h"

namespace granbox {

// Which run a snapshot belongs to (run/checkpoint.h snapshot_identity makes it from the run's
// CheckpointIdentity): the scene's fingerprint (without the keys a resume may change), the
// packing's, the engine and the build's byte format. All zero: not known (a snapshot written
// outside a run, or of an older layout).
struct SnapshotIdentity {
  std::uint64_t scene = 0;
  std::uint64_t packing = 0;
  std::string engine;  // at most 16 bytes are kept
  std::uint64_t format = 0;
  bool operator==(const SnapshotIdentity&) const = default;
};

// What a snapshot file's first bytes say, read before the rest.
struct SnapshotHeader {
  int layout = 0;             // 1, 2 or 3
  bool has_identity = false;  // layout 3
  SnapshotIdentity identity;
  double time = 0.0;
  std::int64_t step = 0;
  std::int32_t intruder_count = 0, body_count = 0, contact_count = 0;
  std::uint64_t file_size = 0;  // the size the counts give, checksum included
};

// A snapshot holds at most this many contact records per body (plus a few): a disk among
// disks touches at most ~20 others even under the runaway check's overlaps.
inline constexpr std::int64_t kMaxSnapshotContactsPerBody = 16;

// Serialises a snapshot (format above).
std::string encode_snapshot(const Snapshot& snapshot, const SnapshotIdentity& identity = {});
// The header of a snapshot file from its first bytes (at least snapshot_header_bytes(),
// fewer only for a file that short); throws std::runtime_error naming `source`.
SnapshotHeader decode_snapshot_header(std::string_view bytes, const std::string& source);
// Bytes decode_snapshot_header needs at most.
std::size_t snapshot_header_bytes();
// Parses encode_snapshot's output; throws std::runtime_error naming `source` when malformed.
// `identity`, when given, receives the run identity (all zero for layouts 1 and 2).
Snapshot decode_snapshot(const std::string& bytes, const std::string& source,
                         SnapshotIdentity* identity = nullptr);

// Writes atomically (write_file_atomic). Throws std::runtime_error on I/O failure.
void write_snapshot_file(const Snapshot& snapshot, const std::string& path,
                         const SnapshotIdentity& identity = {});
// The header only (bounded: a FIFO, a device or a file of another size than its header says
// is refused with InputError naming it).
SnapshotHeader read_snapshot_header(const std::string& path);
// The whole file, bounded by its header (above). Throws InputError for what is not a regular
// file of the right size, std::runtime_error for damaged contents.
Snapshot read_snapshot_file(const std::string& path, SnapshotIdentity* identity = nullptr);

// "snap_000012345.gbs" for step 12345.
std::string snapshot_file_name(std::int64_t step);

// The snapshot files of a run directory, sorted by step.
std::vector<std::string> list_snapshot_files(const std::string& run_dir);

}  // namespace granbox
