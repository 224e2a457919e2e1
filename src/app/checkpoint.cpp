#include "app/checkpoint.h"

#include <stdexcept>
#include <string_view>

#include "core/byte_codec.h"

namespace granbox {
namespace {

constexpr char kMagic[8] = {'G', 'B', 'C', 'K', 'P', 'T', '2', '\n'};

}  // namespace

std::string encode_checkpoint(const RunLoopState& s, const std::string& engine_state) {
  ByteWriter out;
  out.raw(std::string_view(kMagic, sizeof(kMagic)));
  out.value(s.step);
  out.value(s.time);
  out.value(s.wall_time);
  out.value(s.intruder_csv_bytes);
  out.vector(s.drag_sum);
  out.value(s.drag_steps);
  out.value<std::uint64_t>(s.drag_series.size());
  for (const auto& series : s.drag_series) out.vector(series);
  out.value(s.stalled_since);
  out.value(s.snapshots_written);
  out.value(s.energy.initial);
  out.value(s.energy.drive_work);
  out.value<std::uint64_t>(engine_state.size());
  out.raw(engine_state);
  return out.take();
}

void decode_checkpoint(const std::string& bytes, const std::string& source, RunLoopState& s,
                       std::string& engine_state) {
  ByteReader r(bytes, "checkpoint '" + source + "' is truncated or corrupt");
  if (!r.skip_prefix(std::string_view(kMagic, sizeof(kMagic))))
    throw std::runtime_error("'" + source + "' is not a granbox checkpoint");
  s.step = r.value<std::int64_t>();
  s.time = r.value<double>();
  s.wall_time = r.value<double>();
  s.intruder_csv_bytes = r.value<std::int64_t>();
  r.vector(s.drag_sum);
  s.drag_steps = r.value<std::int64_t>();
  const auto n = r.value<std::uint64_t>();
  if (n > 1000000) throw std::runtime_error("checkpoint '" + source + "' is corrupt");
  s.drag_series.resize(n);
  for (auto& series : s.drag_series) r.vector(series);
  s.stalled_since = r.value<double>();
  s.snapshots_written = r.value<std::int32_t>();
  s.energy.initial = r.value<double>();
  s.energy.drive_work = r.value<double>();
  engine_state = std::string(r.raw(r.value<std::uint64_t>()));
  if (!r.done()) throw std::runtime_error("checkpoint '" + source + "' has trailing bytes");
}

}  // namespace granbox
