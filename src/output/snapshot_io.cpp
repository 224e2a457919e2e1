#include "output/snapshot_io.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/byte_codec.h"
#include "core/error.h"

namespace granbox {
namespace {

// Layout 3 adds the run's identity to layout 2, which ends with the checksum of every byte
// before it (core/byte_codec.h seal); layout 1, without either, is still read.
constexpr char kMagic3[8] = {'G', 'B', 'S', 'N', 'A', 'P', '3', '\n'};
constexpr char kMagic2[8] = {'G', 'B', 'S', 'N', 'A', 'P', '2', '\n'};
constexpr char kMagic1[8] = {'G', 'B', 'S', 'N', 'A', 'P', '1', '\n'};
constexpr std::size_t kEngineBytes = 16;
constexpr std::size_t kIdentityBytes = 3 * sizeof(std::uint64_t) + kEngineBytes;
// magic, time, step, three counts
constexpr std::size_t kCountsBytes =
    8 + sizeof(double) + sizeof(std::int64_t) + 3 * sizeof(std::int32_t);

// Bytes per body and per contact record in the file.
constexpr std::size_t kBodyBytes = 2 * sizeof(std::int32_t) + 17 * sizeof(double);
constexpr std::size_t kContactBytes = 2 * sizeof(std::int32_t) + 7 * sizeof(double);

int layout_of(std::string_view magic) {
  if (magic == std::string_view(kMagic3, sizeof(kMagic3))) return 3;
  if (magic == std::string_view(kMagic2, sizeof(kMagic2))) return 2;
  if (magic == std::string_view(kMagic1, sizeof(kMagic1))) return 1;
  return 0;
}

// Reads the header fields after the magic from r (layout given).
SnapshotHeader read_header_fields(ByteReader& r, int layout, const std::string& source) {
  SnapshotHeader h;
  h.layout = layout;
  if (layout == 3) {
    h.has_identity = true;
    h.identity.scene = r.value<std::uint64_t>();
    h.identity.packing = r.value<std::uint64_t>();
    const std::string_view engine = r.raw(kEngineBytes);
    h.identity.engine = std::string(engine.substr(0, engine.find('\0')));
    h.identity.format = r.value<std::uint64_t>();
  }
  h.time = r.value<double>();
  h.step = r.value<std::int64_t>();
  h.intruder_count = r.value<std::int32_t>();
  h.body_count = r.value<std::int32_t>();
  h.contact_count = r.value<std::int32_t>();
  if (h.body_count < 0 || h.contact_count < 0 || h.intruder_count < 0 ||
      h.intruder_count > h.body_count)
    throw std::runtime_error("snapshot file '" + source + "' has an invalid header");
  if (h.contact_count > kMaxSnapshotContactsPerBody * std::int64_t{h.body_count} + 64)
    throw std::runtime_error("snapshot file '" + source + "' is corrupt: its header announces " +
                             std::to_string(h.contact_count) + " contacts among " +
                             std::to_string(h.body_count) + " bodies (at most " +
                             std::to_string(kMaxSnapshotContactsPerBody) + " a body)");
  h.file_size = kCountsBytes + (layout == 3 ? kIdentityBytes : 0) +
                static_cast<std::uint64_t>(h.body_count) * kBodyBytes +
                static_cast<std::uint64_t>(h.contact_count) * kContactBytes +
                (layout >= 2 ? sizeof(std::uint64_t) : 0);
  return h;
}

}  // namespace

std::size_t snapshot_header_bytes() { return kCountsBytes + kIdentityBytes; }

SnapshotHeader decode_snapshot_header(std::string_view bytes, const std::string& source) {
  const int layout = layout_of(bytes.substr(0, 8));
  if (layout == 0) throw std::runtime_error("'" + source + "' is not a granbox snapshot file");
  ByteReader r(bytes, "snapshot file '" + source + "' is truncated");
  r.skip_prefix(bytes.substr(0, 8));
  return read_header_fields(r, layout, source);
}

std::string encode_snapshot(const Snapshot& s, const SnapshotIdentity& identity) {
  ByteWriter out;
  out.raw(std::string_view(kMagic3, sizeof(kMagic3)));
  out.value(identity.scene);
  out.value(identity.packing);
  char engine[kEngineBytes] = {};
  identity.engine.copy(engine, kEngineBytes);
  out.raw(std::string_view(engine, kEngineBytes));
  out.value(identity.format);
  out.value(s.time);
  out.value<std::int64_t>(s.step);
  out.value<std::int32_t>(s.intruder_count);
  out.value<std::int32_t>(static_cast<std::int32_t>(s.bodies.size()));
  out.value<std::int32_t>(static_cast<std::int32_t>(s.contacts.size()));
  for (const BodyState& b : s.bodies) {
    out.value<std::int32_t>(b.id);
    out.value<std::int32_t>(static_cast<std::int32_t>(b.kind));
    for (double v : {b.radius, b.mass, b.inertia, b.position.x(), b.position.y(), b.angle,
                     b.velocity.x(), b.velocity.y(), b.omega, b.contact_force.x(),
                     b.contact_force.y(), b.basal_force.x(), b.basal_force.y(), b.contact_torque,
                     b.basal_torque, b.drive_force.x(), b.drive_force.y()})
      out.value(v);
  }
  for (const ContactRecord& c : s.contacts) {
    out.value<std::int32_t>(c.i);
    out.value<std::int32_t>(c.j);
    for (double v : {c.point.x(), c.point.y(), c.normal.x(), c.normal.y(), c.normal_force,
                     c.tangential_force, c.overlap})
      out.value(v);
  }
  std::string bytes;
  seal(out, bytes);
  return bytes;
}

Snapshot decode_snapshot(const std::string& bytes, const std::string& source,
                         SnapshotIdentity* identity) {
  const std::string_view all(bytes);
  const std::string_view magic = all.substr(0, 8);
  const int layout = layout_of(magic);
  if (layout == 0) throw std::runtime_error("'" + source + "' is not a granbox snapshot file");
  ByteReader r(layout >= 2 ? unseal(all, "snapshot file '" + source + "'") : all,
               "snapshot file '" + source + "' is truncated");
  r.skip_prefix(magic);
  const auto bad = [&](const std::string& what) {
    throw std::runtime_error("snapshot file '" + source + "' is corrupt: " + what + " (at byte " +
                             std::to_string(r.offset()) + ")");
  };
  const SnapshotHeader h = read_header_fields(r, layout, source);
  if (identity) *identity = h.identity;
  Snapshot s;
  s.time = h.time;
  s.step = h.step;
  s.intruder_count = h.intruder_count;
  const std::int32_t body_count = h.body_count;
  const std::int32_t contact_count = h.contact_count;
  if (static_cast<std::size_t>(body_count) > r.left() / kBodyBytes ||
      static_cast<std::size_t>(contact_count) > r.left() / kContactBytes)
    throw std::runtime_error("snapshot file '" + source + "' is truncated");
  s.bodies.resize(static_cast<std::size_t>(body_count));
  for (BodyState& b : s.bodies) {
    b.id = r.value<std::int32_t>();
    const std::int32_t kind = r.value<std::int32_t>();
    if (kind < 0 || kind > 2) bad("invalid body kind " + std::to_string(kind));
    if (b.id != static_cast<int>(&b - s.bodies.data())) bad("body id " + std::to_string(b.id));
    b.kind = static_cast<BodyKind>(kind);
    double v[17];
    for (double& x : v) x = r.value<double>();
    b.radius = v[0];
    b.mass = v[1];
    b.inertia = v[2];
    b.position = {v[3], v[4]};
    b.angle = v[5];
    b.velocity = {v[6], v[7]};
    b.omega = v[8];
    b.contact_force = {v[9], v[10]};
    b.basal_force = {v[11], v[12]};
    b.contact_torque = v[13];
    b.basal_torque = v[14];
    b.drive_force = {v[15], v[16]};
  }
  s.contacts.resize(static_cast<std::size_t>(contact_count));
  for (ContactRecord& c : s.contacts) {
    c.i = r.value<std::int32_t>();
    c.j = r.value<std::int32_t>();
    if (c.i < 0 || c.i >= body_count || c.j >= body_count || (c.j < 0 && c.j < -4))
      bad("contact between bodies " + std::to_string(c.i) + " and " + std::to_string(c.j));
    double v[7];
    for (double& x : v) x = r.value<double>();
    c.point = {v[0], v[1]};
    c.normal = {v[2], v[3]};
    c.normal_force = v[4];
    c.tangential_force = v[5];
    c.overlap = v[6];
  }
  if (!r.done()) throw std::runtime_error("snapshot file '" + source + "' has trailing bytes");
  return s;
}

void write_snapshot_file(const Snapshot& snapshot, const std::string& path,
                         const SnapshotIdentity& identity) {
  write_file_atomic(path, encode_snapshot(snapshot, identity));
}

namespace {

// The header of the open file, and the file held to the size it gives.
SnapshotHeader checked_header(const InputFile& in) {
  const std::string head = in.read_prefix(snapshot_header_bytes());
  SnapshotHeader h;
  try {
    h = decode_snapshot_header(head, in.path());
  } catch (const std::runtime_error& e) {
    throw InputError(in.path(), 0, "", e.what());
  }
  if (in.size() != h.file_size)
    throw InputError(
        in.path(), 0, "",
        "is " + human_bytes(in.size()) + " (" + std::to_string(in.size()) +
            " bytes) where a snapshot of its header's " + std::to_string(h.body_count) +
            " bodies and " + std::to_string(h.contact_count) + " contacts is " +
            std::to_string(h.file_size) +
            " bytes: " + (in.size() < h.file_size ? "truncated" : "it has trailing bytes"));
  return h;
}

}  // namespace

SnapshotHeader read_snapshot_header(const std::string& path) {
  const InputFile in(path, "a snapshot");
  return checked_header(in);
}

Snapshot read_snapshot_file(const std::string& path, SnapshotIdentity* identity) {
  const InputFile in(path, "a snapshot");
  const SnapshotHeader h = checked_header(in);
  return decode_snapshot(in.read_all(h.file_size, "a snapshot of its header's counts"), path,
                         identity);
}

std::string snapshot_file_name(std::int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "snap_%09lld.gbs", static_cast<long long>(step));
  return name;
}

std::vector<std::string> list_snapshot_files(const std::string& run_dir) {
  std::vector<std::string> files;
  const std::filesystem::path dir = std::filesystem::path(run_dir) / "snapshots";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("snap_", 0) == 0 && entry.path().extension() == ".gbs")
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());  // zero-padded step numbers sort in time order
  return files;
}

}  // namespace granbox
