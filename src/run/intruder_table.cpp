#include "run/intruder_table.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/byte_codec.h"

namespace granbox {
namespace {

const std::vector<std::string> kIntruderColumns = {
    "t_s",         "id",   "x_m",  "y_m",        "vx_m_s", "vy_m_s",
    "omega_rad_s", "Fx_N", "Fy_N", "Fdrive_x_N", "drag_N", "drag_mean_N"};

std::string read_prefix(const std::string& path, std::int64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(std::max<std::int64_t>(bytes, 0)), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

}  // namespace

IntruderTable::IntruderTable(std::string path, const DragMeasure& drag)
    : path_(std::move(path)), drag_(drag) {}

void IntruderTable::on_sample(const SampleView& sample) {
  if (!csv_) csv_ = std::make_unique<CsvWriter>(path_, kIntruderColumns);
  const std::vector<BodyState>& intruders = *sample.intruders;
  for (std::size_t k = 0; k < intruders.size(); ++k) {
    const BodyState& b = intruders[k];
    const Vec2 medium = b.contact_force + b.basal_force;
    csv_->row({sample.time, static_cast<double>(b.id), b.position.x(), b.position.y(),
               b.velocity.x(), b.velocity.y(), b.omega, medium.x(), medium.y(), b.drive_force.x(),
               drag_.drags()[k], drag_.interval_means()[k]});
  }
  csv_->flush();
}

void IntruderTable::on_end(nlohmann::json&) {
  if (csv_) csv_->flush();
}

std::string IntruderTable::save_state() {
  ByteWriter out;
  if (csv_) csv_->flush();
  const std::int64_t valid = csv_ ? csv_->bytes_written() : 0;
  out.value<std::int64_t>(valid);
  out.value<std::uint64_t>(fnv1a64(read_prefix(path_, valid)));
  return out.take();
}

std::string IntruderTable::check_saved(const std::string& path, const std::string& bytes) {
  try {
    ByteReader r(bytes, "the intruders.csv state is truncated");
    const auto valid = r.value<std::int64_t>();
    const auto sum = r.value<std::uint64_t>();
    const std::string prefix = read_prefix(path, valid);
    if (static_cast<std::int64_t>(prefix.size()) < valid)
      return path + " is shorter (" + std::to_string(prefix.size()) + " bytes) than the " +
             std::to_string(valid) + " bytes the checkpoint continues";
    if (fnv1a64(prefix) != sum)
      return path + " was changed after the checkpoint was written (its first " +
             std::to_string(valid) + " bytes differ)";
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

void IntruderTable::restore_state(const std::string& bytes) {
  if (const std::string why = check_saved(path_, bytes); !why.empty())
    throw std::runtime_error("cannot resume: " + why);
  ByteReader r(bytes, "checkpoint: the intruders.csv state is truncated");
  const auto valid = r.value<std::int64_t>();
  csv_ = std::make_unique<CsvWriter>(path_, kIntruderColumns.size(), valid);
}

}  // namespace granbox
