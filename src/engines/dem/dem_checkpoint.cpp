// The dem engine's checkpoint: everything that evolves (positions, half-step
// velocities, forces, contact list with tangential history, rebuild reference,
// time, step count), so a restored engine continues bit for bit as the saved
// one would.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/byte_codec.h"
#include "engines/dem/dem_engine_impl.h"

namespace granbox::dem {
namespace {

std::vector<std::vector<double> *> dynamic_arrays(Particles &p) {
  return {&p.x,  &p.y,  &p.vx,     &p.vy,       &p.angle,    &p.omega,
          &p.fx, &p.fy, &p.torque, &p.basal_fx, &p.basal_fy, &p.basal_torque};
}

constexpr char kStateMagic[] = "granbox-dem-state-3";

[[noreturn]] void corrupt(const std::string &what) {
  throw std::runtime_error("dem checkpoint: " + what + " (the state is corrupt)");
}

bool all_finite(const std::vector<double> &v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

bool all_finite(const std::vector<Vec2> &v) {
  return std::all_of(v.begin(), v.end(), [](const Vec2 &x) { return x.allFinite(); });
}

// Every slot names real bodies: first ascending in [0, n), second a later disk or a wall of
// the box (contact_list.h); otherwise a restored list would index outside the particles.
void check_slots(const ContactList &list, int n, const Box &box) {
  const std::vector<int> walls = box_walls(box);
  for (int k = 0; k < list.size(); ++k) {
    const int i = list.first[k], j = list.second[k];
    if (i < 0 || i >= n || (k > 0 && i < list.first[k - 1]))
      corrupt("contact slot " + std::to_string(k) + " names disk " + std::to_string(i));
    const bool wall = j < 0 && std::find(walls.begin(), walls.end(), j) != walls.end();
    if (!wall && (j <= i || j >= n))
      corrupt("contact slot " + std::to_string(k) + " pairs disk " + std::to_string(i) + " with " +
              std::to_string(j));
    if (!std::isfinite(list.spring[k])) corrupt("contact slot " + std::to_string(k));
  }
}

}  // namespace

std::string DemEngine::save_state() const {
  ByteWriter w;
  for (char c : std::string(kStateMagic)) w.value(c);
  w.value(p_.count), w.value(time_), w.value(steps_), w.value(rebuilds_);
  w.value(at_rest_last_), w.value(at_rest_max_), w.value(at_rest_sum_), w.value(census_passes_);
  w.vector(order_);
  for (const auto *v : dynamic_arrays(const_cast<Particles &>(p_))) w.vector(*v);
  w.vector(ref_x_), w.vector(ref_y_), w.vector(drive_force_);
  std::vector<SlotForce> force(list_.size());
  for (int k = 0; k < list_.size(); ++k) force[k] = list_.slot_force(k);
  w.vector(list_.first), w.vector(list_.second), w.vector(list_.spring), w.vector(force);
  // The sleeping flags: the continuation keeps what the saved run would have kept, and counts
  // the same census.
  w.value(static_cast<std::uint8_t>(full_pass_)), w.vector(still_), w.vector(list_.steady);
  // The normal law's own history, for a law that keeps one (the layout of the others is as
  // before such laws existed).
  if (list_.law_history > 0) w.vector(list_.law_state);
  return w.take();
}

void DemEngine::restore_state(const std::string &bytes) {
  ByteReader r(bytes, "dem checkpoint: truncated state");
  for (char c : std::string(kStateMagic))
    if (r.value<char>() != c) throw std::runtime_error("not a dem engine state");
  if (r.value<int>() != p_.count)
    throw std::runtime_error("dem checkpoint: packing has a different number of disks");
  time_ = r.value<double>(), steps_ = r.value<std::int64_t>(), rebuilds_ = r.value<std::int64_t>();
  at_rest_last_ = r.value<std::int64_t>(), at_rest_max_ = r.value<std::int64_t>();
  at_rest_sum_ = r.value<std::int64_t>(), census_passes_ = r.value<std::int64_t>();
  std::vector<int> order;
  r.vector(order);
  if (order != order_) throw std::runtime_error("dem checkpoint: made from a different packing");
  const std::size_t n = static_cast<std::size_t>(p_.count);
  const std::size_t drive_size = drive_force_.size();
  for (auto *v : dynamic_arrays(p_)) {
    r.vector(*v);
    if (v->size() != n || !all_finite(*v))
      corrupt("a body array has the wrong size or a non-finite value");
  }
  r.vector(ref_x_), r.vector(ref_y_), r.vector(drive_force_);
  if (ref_x_.size() != n || ref_y_.size() != n || drive_force_.size() != drive_size ||
      !all_finite(ref_x_) || !all_finite(ref_y_) || !all_finite(drive_force_))
    corrupt("the rebuild reference or the drive force has the wrong size");
  std::vector<SlotForce> force;
  r.vector(list_.first), r.vector(list_.second), r.vector(list_.spring), r.vector(force);
  const std::uint8_t full_pass = r.value<std::uint8_t>();
  std::vector<std::uint8_t> still, steady;
  r.vector(still), r.vector(steady);
  if (list_.law_history > 0) {
    r.vector(list_.law_state);
    if (list_.law_state.size() != list_.first.size() * std::size_t(list_.law_history) ||
        !all_finite(list_.law_state))
      corrupt("the contact law's history has the wrong size or a non-finite value");
  }
  if (!r.done()) throw std::runtime_error("dem checkpoint: trailing bytes");
  const auto flags = [](const std::vector<std::uint8_t> &v) {
    return std::all_of(v.begin(), v.end(), [](std::uint8_t f) { return f <= 1; });
  };
  if (full_pass > 1 || still.size() != n || steady.size() != list_.first.size() || !flags(still) ||
      !flags(steady))
    corrupt("the sleeping flags have the wrong size or value");
  if (force.size() != list_.first.size() || list_.second.size() != list_.first.size() ||
      list_.spring.size() != list_.first.size())
    throw std::runtime_error("dem checkpoint: inconsistent contact list");
  if (!(time_ >= 0.0) || !std::isfinite(time_) || steps_ < 0 || rebuilds_ < 0 ||
      at_rest_last_ < 0 || at_rest_max_ < 0 || at_rest_sum_ < 0 || census_passes_ < 0)
    corrupt("time or step count out of range");
  check_slots(list_, p_.count, box_);
  finish_contact_list(p_, list_);
  for (int k = 0; k < list_.size(); ++k) list_.set_slot_force(k, force[k]);
  list_.steady = std::move(steady);
  still_ = std::move(still);
  full_pass_ = full_pass != 0;
  list_from_flags();
  predict_all();
}

}  // namespace granbox::dem
