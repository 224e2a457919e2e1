// Velocity Verlet with the closing half kick of a step and the opening half
// kick of the next merged into one kick of dt (update_body): between steps vx,
// vy, omega hold the half-step values v_{n+1/2} and fx, fy, torque the forces
// F_n; the reported velocity is v_n = v_{n+1/2} - (dt/2) F_n / m. Drift:
// x_{n+1} = x_n + dt v_{n+1/2}, computed by the same pass as the kick (into
// next_x_, next_y_; the step starts by swapping them in) and the angle at the
// start of that pass, so that a step runs two parallel loops: contacts, then
// bodies.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engines/dem/basal_force.h"
#include "engines/dem/dem_engine_impl.h"

namespace granbox::dem {
namespace {

// Plate friction on a disk whose velocity is imposed: the drive keeps the
// velocity, so there is nothing to stop within a step. Sliding: the full mu_d N
// against v; static (V below v'): the plate holds against the in-plane force up
// to mu_s N.
Vec2 imposed_basal_force(const Vec2 &velocity, const Vec2 &other_force, const BasalLimits &limits) {
  if (limits.sliding && velocity.squaredNorm() > 0.0)
    return -limits.max_force * velocity.normalized();
  return basal_friction_force(Vec2(0.0, 0.0), other_force, 1.0, 0.0, limits);
}

}  // namespace

inline double DemEngine::predict(int i) {
  const Particles &p = p_;
  double x = p.x[i] + dt_ * p.vx[i];
  if (box_.periodic_x) x -= box_.length_x * std::floor(x / box_.length_x);
  const double y = p.y[i] + dt_ * p.vy[i];
  next_x_[i] = x, next_y_[i] = y;
  const double mx = box_.wrap_dx(x - ref_x_[i]), my = y - ref_y_[i];
  return mx * mx + my * my;
}

// After the velocities changed outside a step (set_velocity, restore_state):
// the same arithmetic as the fused pass, so the continuation is bit for bit the
// same.
void DemEngine::predict_all() {
  next_move2_ = 0.0;
  for (int i = 0; i < p_.count; ++i) next_move2_ = std::max(next_move2_, predict(i));
}

// Sums disk i's contact slots in list order (the same order whoever calls it).
void DemEngine::gather_contacts(int i, double &fx_out, double &fy_out, double &tq_out) const {
  double fx = 0.0, fy = 0.0,
         tq = 0.0;  // locals: no store per term through the references
  const BodyForce *entries = list_.contrib.data();
  const int end = list_.offsets[i + 1];
  for (int r = list_.offsets[i]; r < end; ++r) {
    const BodyForce &f = entries[r];
    fx += f.fx, fy += f.fy, tq += f.torque;
  }
  fx_out = fx, fy_out = fy, tq_out = tq;
}

// Sums disk i's contact slots, adds basal friction and driving, kicks the
// velocity and predicts the next position (returns its squared move since the
// last rebuild).
[[gnu::always_inline]] inline double DemEngine::update_body(int i, double kick, double angle_dt) {
  Particles &p = p_;
  if (angle_dt != 0.0) p.angle[i] += angle_dt * p.omega[i];
  double fx, fy, tq;
  gather_contacts(i, fx, fy, tq);
  const bool intruder = i < intruder_count_;
  if (intruder && !velocity_mode_) fx += thrust_;
  const double vx = p.vx[i], vy = p.vy[i], w = p.omega[i], m = p.mass[i], r = p.radius[i];
  const BasalFriction &mu = basal_[p.partner_class[i]];
  // One regime for force and torque, chosen by the slip speed |v| + |omega| r
  // (the fastest point of the face relative to the plate), as the box2d engine
  // does.
  const double speed = std::sqrt(vx * vx + vy * vy);
  const BasalLimits limits =
      basal_limits(mu, m, r, gravity_, speed + std::fabs(w) * r, threshold_speed_);
  bool held = false, spin_held = false;
  const Vec2 basal =
      imposed(i) ? imposed_basal_force(Vec2(vx, vy), Vec2(fx, fy), limits)
                 : basal_friction_force(Vec2(vx, vy), Vec2(fx, fy), m, inverse_dt_, limits, &held);
  const double basal_torque =
      basal_friction_torque(w, tq, p.inertia[i], inverse_dt_, limits, &spin_held);
  const double plate_torque = basal_torque_ ? basal_torque : 0.0;
  p.basal_fx[i] = basal.x(), p.basal_fy[i] = basal.y(), p.basal_torque[i] = plate_torque;
  fx += basal.x(), fy += basal.y(), tq += plate_torque;
  p.fx[i] = fx, p.fy[i] = fy, p.torque[i] = tq;
  if (intruder) drive_force_[i] = velocity_mode_ ? Vec2(-fx, -fy) : Vec2(thrust_, 0.0);
  // Inside a step (kick = dt) a hold below the plate's limit stops the disk within the step:
  // exactly zero (basal_force.h), not the rounded sum. The opening half kick (dt/2) halves.
  const bool full_kick = kick == dt_;
  if (imposed(i)) {
    if (!fix_rotation_) p.omega[i] += kick * tq * p.inv_inertia[i];
  } else {
    if (held && full_kick) {
      p.vx[i] = 0.0, p.vy[i] = 0.0;
    } else {
      p.vx[i] += kick * fx * p.inv_mass[i];
      p.vy[i] += kick * fy * p.inv_mass[i];
    }
    if (spin_held && basal_torque_ && full_kick)
      p.omega[i] = 0.0;
    else
      p.omega[i] += kick * tq * p.inv_inertia[i];
  }
  return predict(i);
}

// update_body, and whether the disk came out still (dem_engine_impl.h).
[[gnu::always_inline]] inline double DemEngine::update_tracked(int i, double kick, double angle_dt,
                                                               std::vector<int> &moving) {
  const double vx = p_.vx[i], vy = p_.vy[i], w = p_.omega[i], angle = p_.angle[i];
  const double move2 = update_body(i, kick, angle_dt);
  const bool still = same_bits(vx, p_.vx[i]) && same_bits(vy, p_.vy[i]) &&
                     same_bits(w, p_.omega[i]) && same_bits(angle, p_.angle[i]) &&
                     same_bits(p_.x[i], next_x_[i]) && same_bits(p_.y[i], next_y_[i]);
  still_[i] = still;
  if (!still || i < intruder_count_) moving.push_back(i);
  return move2;
}

// Contact forces at x_{n+1} with the half-step velocities, then every body's
// resultant, its kick by `kick` (dt inside a step, dt/2 at the start) and its
// next position; the angle advances by angle_dt with the velocity before the
// kick (dt inside a step, 0 at the start). Each loop runs over the threads'
// ranges (dem_threading.cpp).
void DemEngine::evaluate_forces(double history_dt, double kick, double angle_dt) {
  // A pass is sparse (marked slots and disks only) unless the last cannot stand for it or a
  // quarter of the disks moved: then marking costs more than it saves, and everything is
  // evaluated. The choice depends on the lists alone, so it is the same with sleeping off.
  std::size_t moving = 0;
  for (const std::vector<int> &disks : moving_) moving += disks.size();
  const bool sparse = !full_pass_ && 4 * moving < static_cast<std::size_t>(p_.count);
  const std::int64_t at_rest = sparse ? mark_awake() : 0;
  const bool keep = sparse && sleeping_;  // otherwise every slot and disk is evaluated
  const KernelContext ctx{&p_, box_, table_, history_dt, law_->parameters(law_settings_)};
  const int ranges = threads_;
  split_slots();
  using Clock = std::chrono::steady_clock;
  double max_move2 = 0.0;
#pragma omp parallel num_threads(ranges) if (ranges > 1) reduction(max : max_move2)
  {
    // Range t is run by thread t (by thread t mod team if OpenMP gave fewer
    // threads).
    const int team = omp_get_num_threads(), me = omp_get_thread_num();
    for (int t = me; t < ranges; t += team) {  // busy_[t] is written by its thread only
      const auto begin = Clock::now();
      unsteady_[t].clear();
      if (keep)
        law_->compute_marked(ctx, list_, slot_marks_, slot_split_[t], slot_split_[t + 1],
                             unsteady_[t]);
      else
        law_->compute_forces(ctx, list_, slot_split_[t], slot_split_[t + 1], unsteady_[t]);
      busy_[t] += std::chrono::duration<double>(Clock::now() - begin).count();
    }
#pragma omp barrier
    for (int t = me; t < ranges; t += team) {
      const auto begin = Clock::now();
      std::vector<int> &moving = moving_[t];
      moving.clear();
      // A disk left out keeps its bits, and its move since the rebuild, which was within the
      // skin's half when it was last updated (else the list would have been rebuilt and
      // everything evaluated since): the rebuild comes at the same step either way.
      if (keep)
        body_marks_.for_each(body_split_[t], body_split_[t + 1], [&](int i) {
          max_move2 = std::max(max_move2, update_tracked(i, kick, angle_dt, moving));
        });
      else
        for (int i = body_split_[t]; i < body_split_[t + 1]; ++i)
          max_move2 = std::max(max_move2, update_tracked(i, kick, angle_dt, moving));
      busy_[t] += std::chrono::duration<double>(Clock::now() - begin).count();
    }
  }
  next_move2_ = max_move2;
  if (!full_pass_) {  // the passes inside steps; a dense one keeps nothing
    at_rest_last_ = at_rest, at_rest_max_ = std::max(at_rest_max_, at_rest);
    at_rest_sum_ += at_rest, ++census_passes_;
  }
  full_pass_ = false;
  if (ranges > 1 && ++balance_steps_ == 32) rebalance();
}

// What a pass must evaluate, from the last pass's lists: every slot whose history moved or
// that has a disk that is not still, and every disk that is not still or has such a slot.
// The rest have the inputs of their last evaluation, so it would give the same bits.
std::int64_t DemEngine::mark_awake() {
  slot_marks_.clear(list_.size());
  body_marks_.clear(p_.count);
  std::int64_t marked = 0;  // disks
  const auto mark_slot = [&](int k) {
    if (!slot_marks_.set(k)) return;
    marked += body_marks_.set(list_.first[k]);
    if (list_.second[k] >= 0) marked += body_marks_.set(list_.second[k]);
  };
  for (const std::vector<int> &slots : unsteady_)
    for (int k : slots) mark_slot(k);
  for (const std::vector<int> &disks : moving_)
    for (int i : disks) {
      marked += body_marks_.set(i);
      for (int e = list_.offsets[i]; e < list_.offsets[i + 1]; ++e)
        mark_slot(list_.slot_of_entry[e]);
    }
  return static_cast<std::int64_t>(p_.count) - marked;  // intruders are always moving_
}

void DemEngine::list_from_flags() {
  for (auto &v : moving_) v.clear();
  for (auto &v : unsteady_) v.clear();
  for (int i = 0; i < p_.count; ++i)
    if (!still_[i] || i < intruder_count_) moving_[0].push_back(i);
  for (int k = 0; k < list_.size(); ++k)
    if (!list_.steady[k]) unsteady_[0].push_back(k);
}

}  // namespace granbox::dem
