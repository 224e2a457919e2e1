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

namespace granbox {
namespace {

constexpr char kMagic[8] = {'G', 'B', 'S', 'N', 'A', 'P', '1', '\n'};

template <typename T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& source) : bytes_(bytes), source_(source) {}
  template <typename T>
  T get() {
    if (pos_ + sizeof(T) > bytes_.size())
      throw std::runtime_error("snapshot file '" + source_ + "' is truncated");
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  void expect_magic() {
    if (bytes_.size() < sizeof(kMagic) || std::memcmp(bytes_.data(), kMagic, sizeof(kMagic)) != 0)
      throw std::runtime_error("'" + source_ + "' is not a granbox snapshot file");
    pos_ = sizeof(kMagic);
  }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string encode_snapshot(const Snapshot& s) {
  std::string out;
  out.reserve(40 + s.bodies.size() * 144 + s.contacts.size() * 64);
  out.append(kMagic, sizeof(kMagic));
  put(out, s.time);
  put<std::int64_t>(out, s.step);
  put<std::int32_t>(out, s.intruder_count);
  put<std::int32_t>(out, static_cast<std::int32_t>(s.bodies.size()));
  put<std::int32_t>(out, static_cast<std::int32_t>(s.contacts.size()));
  for (const BodyState& b : s.bodies) {
    put<std::int32_t>(out, b.id);
    put<std::int32_t>(out, static_cast<std::int32_t>(b.kind));
    for (double v : {b.radius, b.mass, b.inertia, b.position.x(), b.position.y(), b.angle,
                     b.velocity.x(), b.velocity.y(), b.omega, b.contact_force.x(),
                     b.contact_force.y(), b.basal_force.x(), b.basal_force.y(), b.contact_torque,
                     b.basal_torque, b.drive_force.x(), b.drive_force.y()})
      put(out, v);
  }
  for (const ContactRecord& c : s.contacts) {
    put<std::int32_t>(out, c.i);
    put<std::int32_t>(out, c.j);
    for (double v : {c.point.x(), c.point.y(), c.normal.x(), c.normal.y(), c.normal_force,
                     c.tangential_force, c.overlap})
      put(out, v);
  }
  return out;
}

Snapshot decode_snapshot(const std::string& bytes, const std::string& source) {
  Reader r(bytes, source);
  r.expect_magic();
  Snapshot s;
  s.time = r.get<double>();
  s.step = r.get<std::int64_t>();
  s.intruder_count = r.get<std::int32_t>();
  const std::int32_t body_count = r.get<std::int32_t>();
  const std::int32_t contact_count = r.get<std::int32_t>();
  if (body_count < 0 || contact_count < 0 || s.intruder_count < 0 || s.intruder_count > body_count)
    throw std::runtime_error("snapshot file '" + source + "' has an invalid header");
  s.bodies.resize(static_cast<std::size_t>(body_count));
  for (BodyState& b : s.bodies) {
    b.id = r.get<std::int32_t>();
    const std::int32_t kind = r.get<std::int32_t>();
    if (kind < 0 || kind > 2)
      throw std::runtime_error("snapshot file '" + source + "' has an invalid body kind");
    b.kind = static_cast<BodyKind>(kind);
    double v[17];
    for (double& x : v) x = r.get<double>();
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
    c.i = r.get<std::int32_t>();
    c.j = r.get<std::int32_t>();
    double v[7];
    for (double& x : v) x = r.get<double>();
    c.point = {v[0], v[1]};
    c.normal = {v[2], v[3]};
    c.normal_force = v[4];
    c.tangential_force = v[5];
    c.overlap = v[6];
  }
  if (!r.at_end()) throw std::runtime_error("snapshot file '" + source + "' has trailing bytes");
  return s;
}

void write_snapshot_file(const Snapshot& snapshot, const std::string& path) {
  write_file_atomic(path, encode_snapshot(snapshot));
}

Snapshot read_snapshot_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open snapshot file '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return decode_snapshot(buffer.str(), path);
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
