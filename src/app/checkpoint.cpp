#include "app/checkpoint.h"

#include <stdexcept>
#include <string_view>

#include "core/byte_codec.h"

namespace granbox {
namespace {

// Layout 4 adds the runaway margins seen so far; layout 3 (without them) is still read, its
// margins start at zero.
constexpr char kMagic[8] = {'G', 'B', 'C', 'K', 'P', 'T', '4', '\n'};
constexpr char kMagic3[8] = {'G', 'B', 'C', 'K', 'P', 'T', '3', '\n'};

void put_string(ByteWriter& out, const std::string& s) {
  out.value<std::uint64_t>(s.size());
  out.raw(s);
}

std::string get_string(ByteReader& r) { return std::string(r.raw(r.value<std::uint64_t>())); }

}  // namespace

std::string encode_checkpoint(const RunLoopState& s, const std::string& engine_state) {
  ByteWriter out;
  out.raw(std::string_view(kMagic, sizeof(kMagic)));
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
  return out.take();
}

void decode_checkpoint(const std::string& bytes, const std::string& source, RunLoopState& s,
                       std::string& engine_state) {
  ByteReader r(bytes, "checkpoint '" + source + "' is truncated or corrupt");
  const bool layout4 = r.skip_prefix(std::string_view(kMagic, sizeof(kMagic)));
  if (!layout4 && !r.skip_prefix(std::string_view(kMagic3, sizeof(kMagic3))))
    throw std::runtime_error("'" + source + "' is not a granbox checkpoint (of this version)");
  s.step = r.value<std::int64_t>();
  s.time = r.value<double>();
  s.wall_time = r.value<double>();
  s.stalled_since = r.value<double>();
  s.energy.initial = r.value<double>();
  s.energy.drive_work = r.value<double>();
  s.max_overlap_ratio = layout4 ? r.value<double>() : 0.0;
  s.max_energy_ratio = layout4 ? r.value<double>() : 0.0;
  const auto n = r.value<std::uint64_t>();
  if (n > 1000) throw std::runtime_error("checkpoint '" + source + "' is corrupt");
  s.observers.resize(n);
  for (ObserverState& o : s.observers) {
    o.name = get_string(r);
    o.bytes = get_string(r);
  }
  engine_state = get_string(r);
  if (!r.done()) throw std::runtime_error("checkpoint '" + source + "' has trailing bytes");
}

}  // namespace granbox
