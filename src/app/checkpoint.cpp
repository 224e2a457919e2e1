#include "app/checkpoint.h"

#include <cstring>
#include <stdexcept>

namespace granbox {
namespace {

constexpr char kMagic[8] = {'G', 'B', 'C', 'K', 'P', 'T', '2', '\n'};

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

void put_doubles(std::string& out, const std::vector<double>& v) {
  put<std::uint64_t>(out, v.size());
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

class Reader {
 public:
  Reader(const std::string& b, const std::string& src) : bytes_(b), source_(src) {}
  void need(std::size_t n) {
    if (n > bytes_.size() - pos_)
      throw std::runtime_error("checkpoint '" + source_ + "' is truncated or corrupt");
  }
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::vector<double> doubles() {
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(double)) need(bytes_.size());  // throws
    std::vector<double> v(n);
    std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
    return v;
  }
  std::string rest_block() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    if (pos_ != bytes_.size())
      throw std::runtime_error("checkpoint '" + source_ + "' has trailing bytes");
    return s;
  }
  void magic() {
    need(sizeof(kMagic));
    if (std::memcmp(bytes_.data(), kMagic, sizeof(kMagic)) != 0)
      throw std::runtime_error("'" + source_ + "' is not a granbox checkpoint");
    pos_ = sizeof(kMagic);
  }

 private:
  const std::string& bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string encode_checkpoint(const RunLoopState& s, const std::string& engine_state) {
  std::string out(kMagic, sizeof(kMagic));
  put(out, s.step);
  put(out, s.time);
  put(out, s.wall_time);
  put(out, s.intruder_csv_bytes);
  put_doubles(out, s.drag_sum);
  put(out, s.drag_steps);
  put<std::uint64_t>(out, s.drag_series.size());
  for (const auto& series : s.drag_series) put_doubles(out, series);
  put(out, s.stalled_since);
  put(out, s.snapshots_written);
  put(out, s.energy.initial);
  put(out, s.energy.drive_work);
  put<std::uint64_t>(out, engine_state.size());
  out += engine_state;
  return out;
}

void decode_checkpoint(const std::string& bytes, const std::string& source, RunLoopState& s,
                       std::string& engine_state) {
  Reader r(bytes, source);
  r.magic();
  s.step = r.get<std::int64_t>();
  s.time = r.get<double>();
  s.wall_time = r.get<double>();
  s.intruder_csv_bytes = r.get<std::int64_t>();
  s.drag_sum = r.doubles();
  s.drag_steps = r.get<std::int64_t>();
  const auto n = r.get<std::uint64_t>();
  if (n > 1000000) throw std::runtime_error("checkpoint '" + source + "' is corrupt");
  s.drag_series.resize(n);
  for (auto& series : s.drag_series) series = r.doubles();
  s.stalled_since = r.get<double>();
  s.snapshots_written = r.get<std::int32_t>();
  s.energy.initial = r.get<double>();
  s.energy.drive_work = r.get<double>();
  engine_state = r.rest_block();
}

}  // namespace granbox
