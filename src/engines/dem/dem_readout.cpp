// What the dem engine shows the rest of granbox: BodyState per disk and
// ContactRecord per touching pair, by body id (packing order), whatever order
// the engine keeps the disks in.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "engines/dem/dem_engine_impl.h"

namespace granbox::dem {

// v_n = v_{n+1/2} - (dt/2) F_n / m (an imposed velocity is v_n itself), likewise omega.
DemEngine::Motion DemEngine::reported_motion(int i) const {
  const Particles &p = p_;
  const double back = imposed(i) ? 0.0 : 0.5 * dt_;
  const double spin_back = imposed(i) && fix_rotation_ ? 0.0 : 0.5 * dt_;
  return {p.vx[i] - back * p.fx[i] * p.inv_mass[i], p.vy[i] - back * p.fy[i] * p.inv_mass[i],
          p.omega[i] - spin_back * p.torque[i] * p.inv_inertia[i]};
}

BodyState DemEngine::body_state(int i) const {
  const Particles &p = p_;
  BodyState b;
  b.id = order_[i];
  b.kind = static_cast<BodyKind>(p.kind[i]);
  b.radius = p.radius[i];
  b.mass = p.mass[i];
  b.inertia = p.inertia[i];
  b.position = Vec2(p.x[i], p.y[i]);
  b.angle = p.angle[i];
  const Motion m = reported_motion(i);
  b.velocity = Vec2(m.vx, m.vy);
  b.omega = m.omega;
  double fx, fy, tq;
  gather_contacts(i, fx, fy, tq);
  b.contact_force = Vec2(fx, fy);
  b.contact_torque = tq;
  b.basal_force = Vec2(p.basal_fx[i], p.basal_fy[i]);
  b.basal_torque = p.basal_torque[i];
  if (i < intruder_count_) b.drive_force = drive_force_[i];
  return b;
}

// The arithmetic of body_state without building the BodyStates: one pass in the engine's order
// (each disk's kinetic energy into energy_), then the energy summed in body-id order, the same
// sum as kinetic_energy() over a snapshot. A sum of the values is finite exactly when they all
// are (a huge but finite sum that overflows only makes the caller look closer).
// The per-disk pass runs on the team over the body ranges; maxima and minima are exact in
// any order, the finiteness sum is a flag, and the energy is summed afterwards in body-id
// order: the same figures for any thread count.
bool DemEngine::kinematic_check(KinematicCheck &out) const {
  const Particles &p = p_;
  const int n = p.count;
  energy_.resize(n);
  struct Range {
    double sum = 0.0, max_v2 = 0.0;
    double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
    double min_y = min_x, max_y = -min_x;
  };
  std::vector<Range> ranges(threads_);
  team_->run([&](int t) {
    Range r;
    for (int i = body_split_[t]; i < body_split_[t + 1]; ++i) {
      const Motion m = reported_motion(i);
      const double v2 = m.vx * m.vx + m.vy * m.vy;
      energy_[i] = 0.5 * p.mass[i] * v2 + 0.5 * p.inertia[i] * m.omega * m.omega;
      r.sum += (p.x[i] + p.y[i]) + (m.vx + m.vy) + (m.omega + p.fx[i]) + (p.fy[i] + p.basal_fx[i]) +
               p.basal_fy[i];
      r.max_v2 = std::max(r.max_v2, v2);
      r.min_x = std::min(r.min_x, p.x[i]), r.max_x = std::max(r.max_x, p.x[i]);
      r.min_y = std::min(r.min_y, p.y[i]), r.max_y = std::max(r.max_y, p.y[i]);
    }
    ranges[t] = r;
  });
  Range all;
  bool finite = true;
  for (const Range &r : ranges) {
    finite = finite && std::isfinite(r.sum);
    all.max_v2 = std::max(all.max_v2, r.max_v2);
    all.min_x = std::min(all.min_x, r.min_x), all.max_x = std::max(all.max_x, r.max_x);
    all.min_y = std::min(all.min_y, r.min_y), all.max_y = std::max(all.max_y, r.max_y);
  }
  double energy = 0.0;
  for (int id = 0; id < n; ++id) energy += energy_[index_of_[id]];
  out.finite = finite && std::isfinite(all.max_v2);
  out.max_speed = std::sqrt(all.max_v2);
  out.min_x = all.min_x, out.max_x = all.max_x, out.min_y = all.min_y, out.max_y = all.max_y;
  out.kinetic_energy = energy;
  return true;
}

void DemEngine::append_contact(int k, std::vector<ContactRecord> &out) const {
  const Particles &p = p_;
  const int i = list_.first[k], j = list_.second[k];
  ContactRecord c;
  c.i = order_[i], c.j = j >= 0 ? order_[j] : j;
  double nx, ny;
  if (j >= 0) {
    const double dx = box_.wrap_dx(p.x[j] - p.x[i]), dy = p.y[j] - p.y[i];
    const double reach = p.radius[i] + p.radius[j], d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach) return;
    const double d = std::sqrt(d2);
    nx = dx / d, ny = dy / d, c.overlap = reach - d;
  } else {
    double gap;
    wall_geometry(j, box_, p.x[i], p.y[i], gap, nx, ny);
    if (gap >= p.radius[i]) return;
    c.overlap = p.radius[i] - gap;
  }
  const double arm = p.radius[i] - 0.5 * c.overlap;
  c.normal = Vec2(nx, ny);
  c.point = Vec2(p.x[i] + arm * nx, p.y[i] + arm * ny);
  // The damping can make the applied normal force slightly attractive at the
  // end of a fast collision (LIGGGHTS without limitForce); the record keeps its
  // repulsive part only.
  const SlotForce f = list_.slot_force(k);
  c.normal_force = std::max(0.0, f.fx * nx + f.fy * ny);
  c.tangential_force = -f.fx * ny + f.fy * nx;
  if (c.j >= 0 && c.i > c.j) {  // as body ids i < j: the same contact seen from the other side
    std::swap(c.i, c.j);
    c.normal = -c.normal;  // t flips with n and so does the force on "j": N and
                           // T are unchanged
  }
  out.push_back(c);
}

void DemEngine::snapshot(Snapshot &out, bool with_contacts) const {
  out.time = time_;
  out.step = steps_;
  out.intruder_count = intruder_count_;
  out.bodies.resize(p_.count);
  for (int i = 0; i < p_.count; ++i) out.bodies[order_[i]] = body_state(i);
  out.contacts.clear();
  if (!with_contacts) return;
  for (int k = 0; k < list_.size(); ++k) append_contact(k, out.contacts);
  // Body-id order, whatever order the engine keeps the disks in.
  std::sort(out.contacts.begin(), out.contacts.end(),
            [](const ContactRecord &a, const ContactRecord &b) {
              return a.i != b.i ? a.i < b.i : a.j < b.j;
            });
}

void DemEngine::intruders(std::vector<BodyState> &out) const {
  out.resize(intruder_count_);
  for (int i = 0; i < intruder_count_; ++i) out[i] = body_state(i);
}

}  // namespace granbox::dem
