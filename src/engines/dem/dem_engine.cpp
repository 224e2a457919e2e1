// The dem engine: construction from a scene and a packing, the step, the
// Verlet-list rebuild, its facts and the registry's factory. The other roles:
// dem_engine_impl.h.
#include "engines/dem/dem_engine.h"

#include <algorithm>
#include <utility>

#include "core/error.h"
#include "core/rayleigh.h"
#include "engines/dem/dem_engine_impl.h"
#include "engines/dem/dem_settings.h"
#include "engines/dem/dem_setup.h"
#include "engines/dem/work_split.h"

namespace granbox {
namespace dem {
namespace {

template <class T>
std::size_t bytes(const std::vector<T> &v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

DemEngine::DemEngine(const Scene &scene, const Packing &packing) {
  check_dem_settings(scene);
  law_ = find_normal_law(dem_settings(scene.run).normal_law);
  if (!law_)
    throw InputError(scene.source_path, 0, "run.dem.normal_law",
                     "unknown normal law '" + dem_settings(scene.run).normal_law + "'");
  law_settings_ = dem_settings(scene.run).laws;
  list_.law_history = law_->history_size;
  dt_ = dem_settings(scene.run).dt;
  inverse_dt_ = 1.0 / dt_;
  skin_ = dem_settings(scene.run).skin;
  sleeping_ = dem_settings(scene.run).sleeping;
  threads_ = scene.run.threads;
  intruder_count_ = packing.intruder_count;
  velocity_mode_ = scene.driving.mode == DrivingMode::velocity;
  imposed_velocity_ = scene.driving.velocity;
  thrust_ = scene.driving.thrust;
  fix_rotation_ = scene.driving.fix_rotation;
  basal_ = scene.basal;
  rayleigh_time_ = scene_rayleigh_time(scene);
  make_pair_table(scene, table_);
  box_ = {packing.length_x, packing.length_y, packing.periodic_x};
  order_ = locality_order(packing);
  index_of_.resize(order_.size());
  Packing ordered = packing;
  for (std::size_t k = 0; k < order_.size(); ++k) {
    index_of_[order_[k]] = static_cast<int>(k);
    ordered.disks[k] = packing.disks[order_[k]];
  }
  p_ = make_particles(scene, ordered);
  plate_.resize(p_.count);
  for (int i = 0; i < p_.count; ++i) {
    const bool intruder = p_.partner_class[i] == intruder_class;
    PlateConstants &c = plate_[i];
    const BasalLimits holding = basal_limits_in(basal_, intruder, p_.mass[i], p_.radius[i], false);
    const BasalLimits sliding = basal_limits_in(basal_, intruder, p_.mass[i], p_.radius[i], true);
    c.holding_force = holding.max_force, c.holding_torque = holding.max_torque;
    c.sliding_force = sliding.max_force, c.sliding_torque = sliding.max_torque;
    c.mass_per_dt = p_.mass[i] * inverse_dt_;
    c.inertia_per_dt = p_.inertia[i] * inverse_dt_;
  }
  drive_force_.assign(intruder_count_, Vec2(0, 0));
  for (int i = 0; i < intruder_count_; ++i)
    if (velocity_mode_) p_.vx[i] = imposed_velocity_;
  next_x_.resize(p_.count);
  next_y_.resize(p_.count);
  still_.assign(p_.count, 0);
  moving_.resize(threads_);
  unsteady_.resize(threads_);
  body_split_ = even_split(p_.count, threads_);
  contact_split_ = body_split_;
  slot_split_.resize(threads_ + 1);
  busy_.assign(threads_, 0.0);
  contact_busy_.assign(threads_, 0.0);
  range_move2_.assign(threads_, 0.0);
  team_ = std::make_unique<ThreadTeam>(threads_);
  rebuild();
  evaluate_forces(0.0, 0.5 * dt_,
                  0.0);  // F_0, and the opening half kick to v_{1/2}
  full_pass_ = true;     // the first step's kick and history step differ from this pass's
}

void DemEngine::rebuild() {
  rebuild_contact_list(p_, intruder_count_, box_, skin_, list_);
  ref_x_ = p_.x;
  ref_y_ = p_.y;
  ++rebuilds_;
  full_pass_ = true;  // new slots, and moves measured from the new reference
}

void DemEngine::step() {
  std::swap(p_.x, next_x_);
  std::swap(p_.y, next_y_);
  if (next_move2_ > 0.25 * skin_ * skin_) rebuild();
  evaluate_forces(dt_, dt_, dt_);
  time_ += dt_;
  ++steps_;
}

DemEngineInfo DemEngine::info() const {
  std::size_t total = 0;
  for (const auto *v :
       {&p_.x,      &p_.y,      &p_.vx,     &p_.vy,       &p_.angle,     &p_.omega,
        &p_.fx,     &p_.fy,     &p_.torque, &p_.basal_fx, &p_.basal_fy,  &p_.basal_torque,
        &p_.radius, &p_.height, &p_.mass,   &p_.inertia,  &p_.inv_mass,  &p_.inv_inertia,
        &ref_x_,    &ref_y_,    &next_x_,   &next_y_,     &list_.spring, &list_.law_state})
    total += bytes(*v);
  total += bytes(plate_);
  total += bytes(still_) + bytes(list_.steady) + bytes(list_.cleared) + bytes(list_.slot_of_entry) +
           bytes(slot_marks_.words) + bytes(body_marks_.words);
  for (const auto &v : moving_) total += bytes(v);
  for (const auto &v : unsteady_) total += bytes(v);
  total += bytes(p_.partner_class) + bytes(p_.kind) + bytes(list_.first) + bytes(list_.second) +
           bytes(list_.offsets) + bytes(list_.at_first) + bytes(list_.at_second) +
           bytes(list_.contrib) + bytes(list_.reach) + bytes(list_.constants) +
           bytes(drive_force_) + bytes(order_) + bytes(index_of_);
  return {rayleigh_time_, dt_ / rayleigh_time_, total, rebuilds_, list_.size()};
}

std::vector<std::pair<std::string, double>> DemEngine::diagnostics() const {
  const auto d = [](std::int64_t v) { return static_cast<double>(v); };
  const double mean = census_passes_ > 0 ? d(at_rest_sum_) / d(census_passes_) : 0.0;
  return {{"list_rebuilds", d(rebuilds_)},
          {"disks", d(p_.count)},
          {"disks_at_rest_mean", mean},
          {"disks_at_rest_max", d(at_rest_max_)},
          {"disks_at_rest_at_end", d(at_rest_last_)}};
}

std::vector<std::pair<std::string, double>> DemEngine::census() const {
  const auto d = [](std::int64_t v) { return static_cast<double>(v); };
  return {{"disks_at_rest", d(at_rest_last_)},
          {"disks", d(p_.count)},
          {"contact_slots", d(list_.size())},
          {"list_rebuilds", d(rebuilds_)}};
}

}  // namespace dem

std::unique_ptr<Engine> make_dem_engine(const Scene &scene, const Packing &packing) {
  return std::make_unique<dem::DemEngine>(scene, packing);
}

}  // namespace granbox
