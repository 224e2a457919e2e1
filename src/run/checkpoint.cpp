#include "run/checkpoint.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "core/bounded_read.h"
#include "core/byte_codec.h"
#include "core/number_text.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

// Layout 5 adds the identity and the checksum. Layouts 3 and 4 had neither: they are refused,
// since nothing tells whether their bytes are what was written, or which run they continue.
constexpr char kMagic[8] = {'G', 'B', 'C', 'K', 'P', 'T', '5', '\n'};
constexpr std::string_view kOlderMagic = "GBCKPT";

void put_string(ByteWriter& out, const std::string& s) {
  out.value<std::uint64_t>(s.size());
  out.raw(s);
}

std::string get_string(ByteReader& r) { return std::string(r.raw(r.value<std::uint64_t>())); }

// A resolved scene's "table.key" -> its line without the comment ("key = value"): a comment
// that a later version words otherwise does not make another scene.
std::map<std::string, std::string> scene_keys(const std::string& text) {
  std::map<std::string, std::string> keys;
  std::istringstream in(text);
  std::string line, table;
  while (std::getline(in, line)) {
    if (line.empty() || line.front() == '#') continue;
    if (line.front() == '[') {
      table = line.substr(1, line.find(']') - 1);
      continue;
    }
    const std::size_t eq = line.find(" = ");
    const std::string key = line.substr(0, eq);
    keys[table.empty() ? key : table + "." + key] = without_trailing_comment(line);
  }
  return keys;
}

// Keys a resume may change (checkpoint.h).
bool may_change(const std::string& key) {
  return key == "run.duration" || key == "run.threads" || key == "output.checkpoint_interval" ||
         key == "name";
}

}  // namespace

std::string checkpoint_build_format() {
  return "granbox checkpoint layout 5; " +
         std::string(std::endian::native == std::endian::little ? "little" : "big") +
         "-endian; double " + std::to_string(sizeof(double)) + " bytes, pointer " +
         std::to_string(sizeof(void*)) + " bytes";
}

std::string encode_checkpoint(const RunLoopState& s, const std::string& engine_state) {
  ByteWriter out;
  out.raw(std::string_view(kMagic, sizeof(kMagic)));
  put_string(out, s.identity.scene);
  out.value(s.identity.packing);
  put_string(out, s.identity.engine);
  put_string(out, s.identity.format);
  out.value(s.step);
  out.value(s.time);
  out.value(s.wall_time);
  out.value(s.stalled_since);
  out.value(s.energy.initial);
  out.value(s.energy.drive_work);
  out.value(s.max_overlap_ratio);
  out.value(s.max_energy_ratio);
  out.value<std::uint64_t>(s.observers.size());
  for (const ObserverState& o : s.observers) {
    put_string(out, o.name);
    put_string(out, o.bytes);
  }
  put_string(out, engine_state);
  std::string bytes;
  seal(out, bytes);
  return bytes;
}

void decode_checkpoint(const std::string& bytes, const std::string& source, RunLoopState& s,
                       std::string& engine_state) {
  const std::string_view all(bytes);
  if (all.substr(0, sizeof(kMagic)) != std::string_view(kMagic, sizeof(kMagic))) {
    if (all.size() >= sizeof(kMagic) && all.substr(0, kOlderMagic.size()) == kOlderMagic &&
        all[7] == '\n' && all[6] >= '0' && all[6] <= '9') {
      const int layout = all[6] - '0';
      if (layout < kMagic[6] - '0')
        throw std::runtime_error("checkpoint '" + source + "' was written by an older granbox (" +
                                 "layout " + std::to_string(layout) +
                                 ": no checksum, no identity of its run); it cannot be verified, "
                                 "so it is not resumed: start the run again");
      throw std::runtime_error("checkpoint '" + source + "' was written by a newer granbox (" +
                               "layout " + std::to_string(layout) + "; this build reads layout " +
                               std::string(1, kMagic[6]) +
                               "): resume it with that granbox, or a later one");
    }
    throw std::runtime_error("'" + source + "' is not a granbox checkpoint");
  }
  ByteReader r(unseal(all, "checkpoint '" + source + "'"),
               "checkpoint '" + source + "' is truncated or corrupt");
  r.skip_prefix(std::string_view(kMagic, sizeof(kMagic)));
  s.identity.scene = get_string(r);
  s.identity.packing = r.value<std::uint64_t>();
  s.identity.engine = get_string(r);
  s.identity.format = get_string(r);
  if (s.identity.format != checkpoint_build_format())
    throw std::runtime_error("checkpoint '" + source + "' was written by a build of another byte " +
                             "format (" + s.identity.format +
                             "; this build: " + checkpoint_build_format() + ")");
  s.step = r.value<std::int64_t>();
  s.time = r.value<double>();
  s.wall_time = r.value<double>();
  s.stalled_since = r.value<double>();
  s.energy.initial = r.value<double>();
  s.energy.drive_work = r.value<double>();
  s.max_overlap_ratio = r.value<double>();
  s.max_energy_ratio = r.value<double>();
  const auto n = r.value<std::uint64_t>();
  if (n > 1000)
    throw std::runtime_error("checkpoint '" + source + "' is corrupt (" + std::to_string(n) +
                             " outputs, at byte " + std::to_string(r.offset()) + ")");
  s.observers.resize(n);
  for (ObserverState& o : s.observers) {
    o.name = get_string(r);
    o.bytes = get_string(r);
  }
  engine_state = get_string(r);
  if (!r.done())
    throw std::runtime_error("checkpoint '" + source + "' has trailing bytes (from byte " +
                             std::to_string(r.offset()) + ")");
}

std::string checkpoint_identity_mismatch(const CheckpointIdentity& saved,
                                         const CheckpointIdentity& now) {
  std::vector<std::string> changed;
  const auto before = scene_keys(saved.scene);
  const auto after = scene_keys(now.scene);
  for (const auto& [key, line] : before) {
    const auto it = after.find(key);
    if ((it == after.end() || it->second != line) && !may_change(key)) changed.push_back(key);
  }
  for (const auto& [key, line] : after)
    if (!before.count(key) && !may_change(key)) changed.push_back(key);
  std::string why;
  if (saved.engine != now.engine)
    why = "it was written by the " + saved.engine + " engine, the run's scene names " + now.engine;
  if (!changed.empty()) {
    std::string list;
    for (std::size_t k = 0; k < changed.size() && k < 8; ++k) list += (k ? ", " : "") + changed[k];
    if (changed.size() > 8) list += " and " + std::to_string(changed.size() - 8) + " more";
    why += (why.empty() ? "" : "; ") +
           std::string("the scene differs from the one it continues in ") + list +
           " (a resume may change only run.duration, run.threads and "
           "output.checkpoint_interval)";
  }
  if (saved.packing != now.packing)
    why += (why.empty() ? "" : "; ") +
           std::string("the packing differs from the one it was made from (packing.txt changed)");
  return why;
}

}  // namespace granbox

namespace granbox {

std::uint64_t checkpoint_size_limit(const Scene& scene, const Packing& packing) {
  const double samples = std::ceil(scene.run.duration / scene.run.sample_interval) + 2;
  const double drag = std::isfinite(samples) ? 16.0 * samples * (packing.intruder_count + 1) : 0;
  const std::uint64_t scene_bytes = write_scene_toml(scene).size();
  return kMiB + 2 * scene_bytes + kCheckpointBytesPerDisk * packing.disks.size() +
         static_cast<std::uint64_t>(std::min(drag, 1e15));
}

std::string read_checkpoint_file(const std::string& path, const Scene& scene,
                                 const Packing& packing) {
  return read_bounded(path, "a checkpoint", checkpoint_size_limit(scene, packing),
                      "a checkpoint of this run (" + std::to_string(packing.disks.size()) +
                          " disks, " + std::to_string(packing.intruder_count) +
                          " intruders, run.duration " + format_plain(scene.run.duration) + " s)");
}

std::uint64_t scene_fingerprint(const std::string& resolved_scene) {
  std::uint64_t h = kFnvOffset;
  for (const auto& [key, line] : scene_keys(resolved_scene)) {
    if (may_change(key)) continue;
    h = fnv1a64(line, fnv1a64(std::string_view("\n"), fnv1a64(key, h)));
    h = fnv1a64(std::string_view("\n"), h);
  }
  return h;
}

std::string scene_identity_hex(const Scene& scene) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx",
                static_cast<unsigned long long>(
                    scene_fingerprint(without_comments(write_scene_toml(scene)))));
  return text;
}

SnapshotIdentity snapshot_identity(const CheckpointIdentity& id) {
  SnapshotIdentity s;
  s.scene = scene_fingerprint(id.scene);
  s.packing = id.packing;
  s.engine = id.engine.substr(0, 16);
  s.format = fnv1a64(id.format);
  return s;
}

std::string snapshot_identity_mismatch(const SnapshotIdentity& saved, const SnapshotIdentity& now) {
  std::vector<std::string> parts;
  if (saved.engine != now.engine)
    parts.push_back("it was written by the " + (saved.engine.empty() ? "?" : saved.engine) +
                    " engine, the run's scene names " + now.engine);
  if (saved.scene != now.scene) parts.push_back("its scene differs from the run's scene.toml");
  if (saved.packing != now.packing)
    parts.push_back("its packing differs from the run's packing.txt (another seed or cell?)");
  if (saved.format != now.format)
    parts.push_back("it was written by a build of another byte format");
  std::string why;
  for (const std::string& p : parts) why += (why.empty() ? "" : "; ") + p;
  return why;
}

}  // namespace granbox
