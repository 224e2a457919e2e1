#include "run/intruder_table.h"

namespace granbox {
namespace {

const std::vector<std::string> kIntruderColumns = {
    "t_s",         "id",   "x_m",  "y_m",        "vx_m_s", "vy_m_s",
    "omega_rad_s", "Fx_N", "Fy_N", "Fdrive_x_N", "drag_N", "drag_mean_N"};

}  // namespace

IntruderTable::IntruderTable(std::string path, const DragMeasure& drag)
    : drag_(drag), csv_(std::move(path), kIntruderColumns) {}

void IntruderTable::on_sample(const SampleView& sample) {
  const std::vector<BodyState>& intruders = *sample.intruders;
  for (std::size_t k = 0; k < intruders.size(); ++k) {
    const BodyState& b = intruders[k];
    const Vec2 medium = b.contact_force + b.basal_force;
    csv_.row({sample.time, static_cast<double>(b.id), b.position.x(), b.position.y(),
              b.velocity.x(), b.velocity.y(), b.omega, medium.x(), medium.y(), b.drive_force.x(),
              drag_.drags()[k], drag_.interval_means()[k]});
  }
  csv_.flush();
}

void IntruderTable::on_end(nlohmann::json&) { csv_.flush(); }

std::string IntruderTable::save_state() { return csv_.save_state(); }

void IntruderTable::restore_state(const std::string& bytes) { csv_.restore_state(bytes); }

}  // namespace granbox
