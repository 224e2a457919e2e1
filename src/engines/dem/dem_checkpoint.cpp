// The dem engine's checkpoint: everything that evolves (positions, half-step
// velocities, forces, contact list with tangential history, rebuild reference,
// time, step count), so a restored engine continues bit for bit as the saved
// one would.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/byte_codec.h"
#include "engines/dem/dem_engine_class.h"

namespace granbox::dem {
namespace {

std::vector<std::vector<double> *> dynamic_arrays(Particles &p) {
  return {&p.x,  &p.y,  &p.vx,     &p.vy,       &p.angle,    &p.omega,
          &p.fx, &p.fy, &p.torque, &p.basal_fx, &p.basal_fy, &p.basal_torque};
}

constexpr char kStateMagic[] = "granbox-dem-state-2";

}  // namespace

std::string DemEngine::save_state() const {
  ByteWriter w;
  for (char c : std::string(kStateMagic)) w.value(c);
  w.value(p_.count), w.value(time_), w.value(steps_), w.value(rebuilds_);
  w.vector(order_);
  for (const auto *v : dynamic_arrays(const_cast<Particles &>(p_))) w.vector(*v);
  w.vector(ref_x_), w.vector(ref_y_), w.vector(drive_force_);
  std::vector<SlotForce> force(list_.size());
  for (int k = 0; k < list_.size(); ++k) force[k] = list_.slot_force(k);
  w.vector(list_.first), w.vector(list_.second), w.vector(list_.spring), w.vector(force);
  return w.take();
}

void DemEngine::restore_state(const std::string &bytes) {
  ByteReader r(bytes, "dem checkpoint: truncated state");
  for (char c : std::string(kStateMagic))
    if (r.value<char>() != c) throw std::runtime_error("not a dem engine state");
  if (r.value<int>() != p_.count)
    throw std::runtime_error("dem checkpoint: packing has a different number of disks");
  time_ = r.value<double>(), steps_ = r.value<std::int64_t>(), rebuilds_ = r.value<std::int64_t>();
  std::vector<int> order;
  r.vector(order);
  if (order != order_) throw std::runtime_error("dem checkpoint: made from a different packing");
  for (auto *v : dynamic_arrays(p_)) r.vector(*v);
  r.vector(ref_x_), r.vector(ref_y_), r.vector(drive_force_);
  std::vector<SlotForce> force;
  r.vector(list_.first), r.vector(list_.second), r.vector(list_.spring), r.vector(force);
  if (!r.done()) throw std::runtime_error("dem checkpoint: trailing bytes");
  if (force.size() != list_.first.size() || list_.second.size() != list_.first.size() ||
      list_.spring.size() != list_.first.size())
    throw std::runtime_error("dem checkpoint: inconsistent contact list");
  finish_contact_list(p_, list_);
  for (int k = 0; k < list_.size(); ++k) list_.set_slot_force(k, force[k]);
  predict_all();
}

}  // namespace granbox::dem
