// Velocity Verlet with the closing half kick of a step and the opening half
// kick of the next merged into one kick of dt (update_body): between steps vx,
// vy, omega hold the half-step values v_{n+1/2} and fx, fy, torque the forces
// F_n; the reported velocity is v_n = v_{n+1/2} - (dt/2) F_n / m. Drift:
// x_{n+1} = x_n + dt v_{n+1/2}, computed by the same pass as the kick (into
// next_x_, next_y_; the step starts by swapping them in) and the angle at the
// start of that pass, so that a step runs two parallel loops: contacts, then
// bodies.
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
  return basal_friction_force(Vec2(0.0, 0.0), other_force, 0.0, limits);
}

}  // namespace

// What a body update reads and writes, copied into a local (body_pass) so that the compiler
// keeps it in registers: reached through the engine's vectors, every store of a still flag (a
// byte, which may alias anything) would reload them all.
struct DemEngine::BodyPass {
  double *x, *y, *vx, *vy, *angle, *omega, *fx, *fy, *torque;
  double *basal_fx, *basal_fy, *basal_torque, *next_x, *next_y;
  const double *ref_x, *ref_y, *radius, *inv_mass, *inv_inertia;
  const PlateConstants *plate;
  std::uint8_t *still;
  Vec2 *drive_force;
  const BodyForce *contrib;
  const int *offsets;
  Box box;
  double dt, thrust, threshold_speed;
  int intruder_count;
  bool velocity_mode, fix_rotation, plate_torque_on;  // plate_torque_on: basal_torque_

  bool imposed(int i) const { return velocity_mode && i < intruder_count; }
  double predict(int i) const;
  void gather_contacts(int i) const;
  // kGrain: i is known to be a grain (i >= intruder_count), the loop without the intruders'
  // branches.
  template <bool kGrain>
  double update_body(int i, double kick, double angle_dt) const;
  template <bool kGrain>
  double update_tracked(int i, double kick, double angle_dt, std::vector<int> &moving) const;
};

DemEngine::BodyPass DemEngine::body_pass() {
  Particles &p = p_;
  return {p.x.data(),
          p.y.data(),
          p.vx.data(),
          p.vy.data(),
          p.angle.data(),
          p.omega.data(),
          p.fx.data(),
          p.fy.data(),
          p.torque.data(),
          p.basal_fx.data(),
          p.basal_fy.data(),
          p.basal_torque.data(),
          next_x_.data(),
          next_y_.data(),
          ref_x_.data(),
          ref_y_.data(),
          p.radius.data(),
          p.inv_mass.data(),
          p.inv_inertia.data(),
          plate_.data(),
          still_.data(),
          drive_force_.data(),
          list_.contrib.data(),
          list_.offsets.data(),
          box_,
          dt_,
          thrust_,
          basal_.threshold_speed,
          intruder_count_,
          velocity_mode_,
          fix_rotation_,
          basal_torque_};
}

// Disk i's next position x + dt v (into next_x, next_y); returns its squared move since the
// last rebuild.
[[gnu::always_inline]] inline double DemEngine::BodyPass::predict(int i) const {
  double nx = x[i] + dt * vx[i];
  if (box.periodic_x) nx -= box.length_x * std::floor(nx / box.length_x);
  const double ny = y[i] + dt * vy[i];
  next_x[i] = nx, next_y[i] = ny;
  const double mx = box.wrap_dx(nx - ref_x[i]), my = ny - ref_y[i];
  return mx * mx + my * my;
}

// After the velocities changed outside a step (set_velocity, restore_state):
// the same arithmetic as the fused pass, so the continuation is bit for bit the
// same.
void DemEngine::predict_all() {
  const BodyPass pass = body_pass();
  next_move2_ = 0.0;
  for (int i = 0; i < p_.count; ++i) next_move2_ = std::max(next_move2_, pass.predict(i));
}

// Disk i's contact slots summed in list order (the same order whoever calls it).
[[gnu::always_inline]] inline void sum_entries(const BodyForce *entries, int begin, int end,
                                               double &fx_out, double &fy_out, double &tq_out) {
  double fx = 0.0, fy = 0.0, tq = 0.0;  // locals: no store per term through the references
  for (int r = begin; r < end; ++r) {
    const BodyForce &f = entries[r];
    fx += f.fx, fy += f.fy, tq += f.torque;
  }
  fx_out = fx, fy_out = fy, tq_out = tq;
}

void DemEngine::gather_contacts(int i, double &fx, double &fy, double &tq) const {
  sum_entries(list_.contrib.data(), list_.offsets[i], list_.offsets[i + 1], fx, fy, tq);
}

// Disk i's contact sums into fx, fy, torque (update_body takes them from there).
[[gnu::always_inline]] inline void DemEngine::BodyPass::gather_contacts(int i) const {
  sum_entries(contrib, offsets[i], offsets[i + 1], fx[i], fy[i], torque[i]);
}

// Takes disk i's contact sums (in fx, fy, torque), adds basal friction and driving, kicks the
// velocity and predicts the next position (returns its squared move since the
// last rebuild).
template <bool kGrain>
[[gnu::always_inline]] inline double DemEngine::BodyPass::update_body(int i, double kick,
                                                                      double angle_dt) const {
  if (angle_dt != 0.0) angle[i] += angle_dt * omega[i];
  double f_x = fx[i], f_y = fy[i], tq = torque[i];
  const bool intruder = !kGrain && i < intruder_count;
  if (intruder && !velocity_mode) f_x += thrust;
  const double v_x = vx[i], v_y = vy[i], w = omega[i], r = radius[i];
  const PlateConstants &c = plate[i];
  // One regime for force and torque, chosen by the slip speed |v| + |omega| r
  // (the fastest point of the face relative to the plate), as the box2d engine
  // does. A disk at rest has |v| = +0 without the square root (the same bits).
  const double speed = (v_x == 0.0 && v_y == 0.0) ? 0.0 : std::sqrt(v_x * v_x + v_y * v_y);
  const bool sliding = slip_speed(speed, w, r) >= threshold_speed;
  const BasalLimits limits{sliding ? c.sliding_force : c.holding_force,
                           sliding ? c.sliding_torque : c.holding_torque, sliding};
  bool held = false, spin_held = false;
  const bool is_imposed = !kGrain && imposed(i);
  const Vec2 basal = is_imposed ? imposed_basal_force(Vec2(v_x, v_y), Vec2(f_x, f_y), limits)
                                : basal_friction_force(Vec2(v_x, v_y), Vec2(f_x, f_y),
                                                       c.mass_per_dt, limits, &held);
  const double plate_torque_now =
      basal_friction_torque(w, tq, c.inertia_per_dt, limits, &spin_held);
  const double plate_torque = plate_torque_on ? plate_torque_now : 0.0;
  basal_fx[i] = basal.x(), basal_fy[i] = basal.y(), basal_torque[i] = plate_torque;
  f_x += basal.x(), f_y += basal.y(), tq += plate_torque;
  fx[i] = f_x, fy[i] = f_y, torque[i] = tq;
  if (intruder) drive_force[i] = velocity_mode ? Vec2(-f_x, -f_y) : Vec2(thrust, 0.0);
  // Inside a step (kick = dt) a hold below the plate's limit stops the disk within the step:
  // exactly zero (basal_force.h), not the rounded sum. The opening half kick (dt/2) halves.
  const bool full_kick = kick == dt;
  if (is_imposed) {
    if (!fix_rotation) omega[i] += kick * tq * inv_inertia[i];
  } else {
    if (held && full_kick) {
      vx[i] = 0.0, vy[i] = 0.0;
    } else {
      vx[i] += kick * f_x * inv_mass[i];
      vy[i] += kick * f_y * inv_mass[i];
    }
    if (spin_held && plate_torque_on && full_kick)
      omega[i] = 0.0;
    else
      omega[i] += kick * tq * inv_inertia[i];
  }
  return predict(i);
}

// update_body, and whether the disk came out still (dem_engine_impl.h).
template <bool kGrain>
[[gnu::always_inline]] inline double DemEngine::BodyPass::update_tracked(
    int i, double kick, double angle_dt, std::vector<int> &moving) const {
  const double v_x = vx[i], v_y = vy[i], w = omega[i], a = angle[i];
  const double move2 = update_body<kGrain>(i, kick, angle_dt);
  const bool is_still = same_bits(v_x, vx[i]) && same_bits(v_y, vy[i]) && same_bits(w, omega[i]) &&
                        same_bits(a, angle[i]) && same_bits(x[i], next_x[i]) &&
                        same_bits(y[i], next_y[i]);
  still[i] = is_still;
  if (!is_still || (!kGrain && i < intruder_count)) moving.push_back(i);
  return move2;
}

// Contact forces at x_{n+1} with the half-step velocities, then every body's
// resultant, its kick by `kick` (dt inside a step, dt/2 at the start) and its
// next position; the angle advances by angle_dt with the velocity before the
// kick (dt inside a step, 0 at the start). Each loop runs over the threads'
// ranges (dem_threading.cpp), on the engine's team (thread_team.h).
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
  const BodyPass pass = body_pass();
  using Clock = std::chrono::steady_clock;
  // Range t is run by team member t; each writes its own entries of the per-range vectors.
  team_->run([&](int t) {
    auto begin = Clock::now();
    unsteady_[t].clear();
    if (keep)
      law_->compute_marked(ctx, list_, slot_marks_, slot_split_[t], slot_split_[t + 1],
                           unsteady_[t]);
    else
      law_->compute_forces(ctx, list_, slot_split_[t], slot_split_[t + 1], unsteady_[t]);
    contact_busy_[t] += std::chrono::duration<double>(Clock::now() - begin).count();
    team_->barrier();
    begin = Clock::now();
    std::vector<int> &moving = moving_[t];
    moving.clear();
    double max_move2 = 0.0;
    // A disk left out keeps its bits, and its move since the rebuild, which was within the
    // skin's half when it was last updated (else the list would have been rebuilt and
    // everything evaluated since): the rebuild comes at the same step either way.
    // The contact sums first (into fx, fy, torque), then the bodies: two short loops
    // overlap more disks in flight than one long one.
    if (keep) {
      body_marks_.for_each(body_split_[t], body_split_[t + 1],
                           [&](int i) { pass.gather_contacts(i); });
      body_marks_.for_each(body_split_[t], body_split_[t + 1], [&](int i) {
        max_move2 = std::max(max_move2, pass.update_tracked<false>(i, kick, angle_dt, moving));
      });
    } else {
      const int begin_i = body_split_[t], end_i = body_split_[t + 1];
      for (int i = begin_i; i < end_i; ++i) pass.gather_contacts(i);
      const int grains_from = std::clamp(intruder_count_, begin_i, end_i);
      for (int i = begin_i; i < grains_from; ++i)
        max_move2 = std::max(max_move2, pass.update_tracked<false>(i, kick, angle_dt, moving));
      for (int i = grains_from; i < end_i; ++i)
        max_move2 = std::max(max_move2, pass.update_tracked<true>(i, kick, angle_dt, moving));
    }
    range_move2_[t] = max_move2;
    busy_[t] += std::chrono::duration<double>(Clock::now() - begin).count();
  });
  double max_move2 = 0.0;  // max is exact: the same whatever the ranges
  for (int t = 0; t < ranges; ++t) max_move2 = std::max(max_move2, range_move2_[t]);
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
