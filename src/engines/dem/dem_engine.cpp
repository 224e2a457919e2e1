#include "engines/dem/dem_engine.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/basal.h"
#include "core/error.h"
#include "core/rayleigh.h"
#include "engines/dem/basal_force.h"
#include "engines/dem/checkpoint_io.h"
#include "engines/dem/contact_list.h"
#include "engines/dem/dem_setup.h"
#include "engines/dem/law_registry.h"
#include "engines/dem/particles.h"
#include "engines/dem/work_split.h"

namespace granbox {
namespace dem {
namespace {

template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

class DemEngine final : public Engine {
 public:
  DemEngine(const Scene& scene, const Packing& packing);
  std::string_view name() const override { return "dem"; }
  double dt() const override { return dt_; }
  double time() const override { return time_; }
  std::int64_t steps() const override { return steps_; }
  void step() override;
  void snapshot(Snapshot& out, bool with_contacts) const override;
  void intruders(std::vector<BodyState>& out) const override;
  bool supports_checkpoints() const override { return true; }
  std::string save_state() const override;
  void restore_state(const std::string& bytes) override;
  DemEngineInfo info() const;
  void set_basal_torque(bool enabled) { basal_torque_ = enabled; }
  // Sets v_n; stored is v_{n+1/2} = v_n + (dt/2) F_n / m.
  void set_velocity(int body_id, const Vec2& velocity, double omega) {
    const int body = index_of_.at(body_id);
    const double half = 0.5 * dt_;
    p_.vx.at(body) = velocity.x() + half * p_.fx[body] * p_.inv_mass[body];
    p_.vy.at(body) = velocity.y() + half * p_.fy[body] * p_.inv_mass[body];
    p_.omega.at(body) = omega + half * p_.torque[body] * p_.inv_inertia[body];
    predict_all();
  }

 private:
  bool imposed(int i) const { return velocity_mode_ && i < intruder_count_; }
  double predict(int i);  // next position of body i; returns its squared move since the rebuild
  void predict_all();
  void rebuild();
  void evaluate_forces(double history_dt, double kick, double angle_dt);
  void rebalance();
  void gather_contacts(int i, double& fx, double& fy, double& torque) const;
  double update_body(int i, double kick, double angle_dt);
  BodyState body_state(int i) const;
  void append_contact(int k, std::vector<ContactRecord>& out) const;

  double dt_ = 0.0;
  double inverse_dt_ = 0.0;  // 1/s
  double skin_ = 0.0;
  int threads_ = 1;
  int intruder_count_ = 0;
  bool velocity_mode_ = true;
  double imposed_velocity_ = 0.0;  // m/s
  double thrust_ = 0.0;            // N
  bool fix_rotation_ = true;
  bool basal_torque_ = true;      // false: no plate torque (peer comparisons only)
  BasalFriction basal_[2];        // per PartnerClass (grain, intruder)
  double gravity_ = 0.0;          // m/s^2
  double threshold_speed_ = 0.0;  // m/s
  double rayleigh_time_ = 0.0;    // s
  const NormalLawEntry* law_ = nullptr;
  PairConstants table_[9];  // [3 * class_i + class_j]
  Box box_;
  Particles p_;                // in locality order (locality_order)
  std::vector<int> order_;     // internal index -> body id (packing index)
  std::vector<int> index_of_;  // body id -> internal index
  ContactList list_;
  std::vector<double> ref_x_, ref_y_;    // positions at the last rebuild, m
  std::vector<double> next_x_, next_y_;  // x_{n+1} = x_n + dt v_{n+1/2}, m
  double next_move2_ = 0.0;              // largest squared move of next_ since the rebuild, m^2
  std::vector<Vec2> drive_force_;        // per intruder, N
  std::int64_t rebuilds_ = 0;
  // Work sharing (work_split.h): thread t takes the disks [body_split_[t], body_split_[t+1])
  // and the slots whose first disk is among them, a contiguous, spatially compact range each;
  // the split follows the threads' measured speed every 32 steps.
  std::vector<int> body_split_;
  std::vector<int> slot_split_;
  std::vector<double> busy_;  // per thread, s of work since the last rebalance
  int balance_steps_ = 0;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
};

DemEngine::DemEngine(const Scene& scene, const Packing& packing) {
  check_dem_settings(scene);
  law_ = find_normal_law(scene.run.dem.normal_law);
  if (!law_)
    throw InputError(scene.source_path, 0, "run.dem.normal_law",
                     "unknown normal law '" + scene.run.dem.normal_law + "'");
  dt_ = scene.run.dem.dt;
  inverse_dt_ = 1.0 / dt_;
  skin_ = scene.run.dem.skin;
  threads_ = scene.run.threads;
  intruder_count_ = packing.intruder_count;
  velocity_mode_ = scene.driving.mode == DrivingMode::velocity;
  imposed_velocity_ = scene.driving.velocity;
  thrust_ = scene.driving.thrust;
  fix_rotation_ = scene.driving.fix_rotation;
  basal_[grain_class] = scene.basal.grain;
  basal_[intruder_class] = scene.basal.intruder;
  gravity_ = scene.basal.gravity;
  threshold_speed_ = scene.basal.threshold_speed;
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
  drive_force_.assign(intruder_count_, Vec2(0, 0));
  for (int i = 0; i < intruder_count_; ++i)
    if (velocity_mode_) p_.vx[i] = imposed_velocity_;
  next_x_.resize(p_.count);
  next_y_.resize(p_.count);
  body_split_ = even_split(p_.count, threads_);
  slot_split_.resize(threads_ + 1);
  busy_.assign(threads_, 0.0);
  rebuild();
  evaluate_forces(0.0, 0.5 * dt_, 0.0);  // F_0, and the opening half kick to v_{1/2}
}

// Velocity Verlet with the closing half kick of a step and the opening half kick of the next
// merged into one kick of dt (update_body): between steps vx, vy, omega hold the half-step
// values v_{n+1/2} and fx, fy, torque the forces F_n; the reported velocity is
// v_n = v_{n+1/2} - (dt/2) F_n / m. Drift: x_{n+1} = x_n + dt v_{n+1/2}, computed by the same
// pass as the kick (into next_x_, next_y_; the step starts by swapping them in) and the angle
// at the start of that pass, so that a step runs two parallel loops: contacts, then bodies.
inline double DemEngine::predict(int i) {
  const Particles& p = p_;
  double x = p.x[i] + dt_ * p.vx[i];
  if (box_.periodic_x) x -= box_.length_x * std::floor(x / box_.length_x);
  const double y = p.y[i] + dt_ * p.vy[i];
  next_x_[i] = x, next_y_[i] = y;
  const double mx = box_.wrap_dx(x - ref_x_[i]), my = y - ref_y_[i];
  return mx * mx + my * my;
}

// After the velocities changed outside a step (set_velocity, restore_state): the same
// arithmetic as the fused pass, so the continuation is bit for bit the same.
void DemEngine::predict_all() {
  next_move2_ = 0.0;
  for (int i = 0; i < p_.count; ++i) next_move2_ = std::max(next_move2_, predict(i));
}

void DemEngine::rebuild() {
  rebuild_contact_list(p_, intruder_count_, box_, skin_, list_);
  ref_x_ = p_.x;
  ref_y_ = p_.y;
  ++rebuilds_;
}

void DemEngine::step() {
  std::swap(p_.x, next_x_);
  std::swap(p_.y, next_y_);
  if (next_move2_ > 0.25 * skin_ * skin_) rebuild();
  evaluate_forces(dt_, dt_, dt_);
  time_ += dt_;
  ++steps_;
}

// Contact forces at x_{n+1} with the half-step velocities, then every body's resultant, its
// kick by `kick` (dt inside a step, dt/2 at the start) and its next position; the angle
// advances by angle_dt with the velocity before the kick (dt inside a step, 0 at the start).
void DemEngine::evaluate_forces(double history_dt, double kick, double angle_dt) {
  const KernelContext ctx{&p_, box_, table_, history_dt};
  const int ranges = threads_;
  for (int t = 0; t <= ranges; ++t)
    slot_split_[t] =
        static_cast<int>(std::lower_bound(list_.first.begin(), list_.first.end(), body_split_[t]) -
                         list_.first.begin());
  using Clock = std::chrono::steady_clock;
  double max_move2 = 0.0;
#pragma omp parallel num_threads(ranges) if (ranges > 1) reduction(max : max_move2)
  {
    // Range t is run by thread t (by thread t mod team if OpenMP gave fewer threads).
    const int team = omp_get_num_threads(), me = omp_get_thread_num();
    for (int t = me; t < ranges; t += team) {  // busy_[t] is written by its thread only
      const auto begin = Clock::now();
      law_->compute_forces(ctx, list_, slot_split_[t], slot_split_[t + 1]);
      busy_[t] += std::chrono::duration<double>(Clock::now() - begin).count();
    }
#pragma omp barrier
    for (int t = me; t < ranges; t += team) {
      const auto begin = Clock::now();
      for (int i = body_split_[t]; i < body_split_[t + 1]; ++i)
        max_move2 = std::max(max_move2, update_body(i, kick, angle_dt));
      busy_[t] += std::chrono::duration<double>(Clock::now() - begin).count();
    }
  }
  next_move2_ = max_move2;
  if (ranges > 1 && ++balance_steps_ == 32) rebalance();
}

void DemEngine::rebalance() {
  rebalance_split(body_split_, busy_);
  std::fill(busy_.begin(), busy_.end(), 0.0);
  balance_steps_ = 0;
}

// Sums body i's contact slots in list order (the same order whoever calls it).
inline void DemEngine::gather_contacts(int i, double& fx_out, double& fy_out,
                                       double& tq_out) const {
  double fx = 0.0, fy = 0.0, tq = 0.0;  // locals: no store per term through the references
  const BodyForce* entries = list_.contrib.data();
  const int end = list_.offsets[i + 1];
  for (int r = list_.offsets[i]; r < end; ++r) {
    const BodyForce& f = entries[r];
    fx += f.fx, fy += f.fy, tq += f.torque;
  }
  fx_out = fx, fy_out = fy, tq_out = tq;
}

// Plate friction on a disk whose velocity is imposed: the drive keeps the velocity, so there is
// nothing to stop within a step. Sliding: the full mu_d N against v; static (V below v'): the
// plate holds against the in-plane force up to mu_s N.
Vec2 imposed_basal_force(const Vec2& velocity, const Vec2& other_force, const BasalLimits& limits) {
  if (limits.sliding && velocity.squaredNorm() > 0.0)
    return -limits.max_force * velocity.normalized();
  return basal_friction_force(Vec2(0.0, 0.0), other_force, 1.0, 0.0, limits);
}

// Sums body i's contact slots, adds basal friction and driving, kicks the velocity and
// predicts the next position (returns its squared move since the last rebuild).
double DemEngine::update_body(int i, double kick, double angle_dt) {
  Particles& p = p_;
  if (angle_dt != 0.0) p.angle[i] += angle_dt * p.omega[i];
  double fx, fy, tq;
  gather_contacts(i, fx, fy, tq);
  const bool intruder = i < intruder_count_;
  if (intruder && !velocity_mode_) fx += thrust_;
  const double vx = p.vx[i], vy = p.vy[i], w = p.omega[i], m = p.mass[i], r = p.radius[i];
  const BasalFriction& mu = basal_[p.partner_class[i]];
  // One regime for force and torque, chosen by the slip speed |v| + |omega| r (the fastest
  // point of the face relative to the plate), as the box2d engine does.
  const double speed = std::sqrt(vx * vx + vy * vy);
  const BasalLimits limits =
      basal_limits(mu, m, r, gravity_, speed + std::fabs(w) * r, threshold_speed_);
  const Vec2 basal = imposed(i)
                         ? imposed_basal_force(Vec2(vx, vy), Vec2(fx, fy), limits)
                         : basal_friction_force(Vec2(vx, vy), Vec2(fx, fy), m, inverse_dt_, limits);
  const double basal_torque = basal_friction_torque(w, tq, p.inertia[i], inverse_dt_, limits);
  const double plate_torque = basal_torque_ ? basal_torque : 0.0;
  p.basal_fx[i] = basal.x(), p.basal_fy[i] = basal.y(), p.basal_torque[i] = plate_torque;
  fx += basal.x(), fy += basal.y(), tq += plate_torque;
  p.fx[i] = fx, p.fy[i] = fy, p.torque[i] = tq;
  if (intruder) drive_force_[i] = velocity_mode_ ? Vec2(-fx, -fy) : Vec2(thrust_, 0.0);
  if (imposed(i)) {
    if (!fix_rotation_) p.omega[i] += kick * tq * p.inv_inertia[i];
  } else {
    p.vx[i] += kick * fx * p.inv_mass[i];
    p.vy[i] += kick * fy * p.inv_mass[i];
    p.omega[i] += kick * tq * p.inv_inertia[i];
  }
  return predict(i);
}

BodyState DemEngine::body_state(int i) const {
  const Particles& p = p_;
  BodyState b;
  b.id = order_[i];
  b.kind = static_cast<BodyKind>(p.kind[i]);
  b.radius = p.radius[i];
  b.mass = p.mass[i];
  b.inertia = p.inertia[i];
  b.position = Vec2(p.x[i], p.y[i]);
  b.angle = p.angle[i];
  const double back = imposed(i) ? 0.0 : 0.5 * dt_;  // v_n = v_{n+1/2} - (dt/2) F_n / m
  b.velocity =
      Vec2(p.vx[i] - back * p.fx[i] * p.inv_mass[i], p.vy[i] - back * p.fy[i] * p.inv_mass[i]);
  const double spin_back = imposed(i) && fix_rotation_ ? 0.0 : 0.5 * dt_;
  b.omega = p.omega[i] - spin_back * p.torque[i] * p.inv_inertia[i];
  double fx, fy, tq;
  gather_contacts(i, fx, fy, tq);
  b.contact_force = Vec2(fx, fy);
  b.contact_torque = tq;
  b.basal_force = Vec2(p.basal_fx[i], p.basal_fy[i]);
  b.basal_torque = p.basal_torque[i];
  if (i < intruder_count_) b.drive_force = drive_force_[i];
  return b;
}

void DemEngine::append_contact(int k, std::vector<ContactRecord>& out) const {
  const Particles& p = p_;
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
  // The damping can make the applied normal force slightly attractive at the end of a fast
  // collision (LIGGGHTS without limitForce); the record keeps its repulsive part only.
  const SlotForce f = list_.slot_force(k);
  c.normal_force = std::max(0.0, f.fx * nx + f.fy * ny);
  c.tangential_force = -f.fx * ny + f.fy * nx;
  if (c.j >= 0 && c.i > c.j) {  // as body ids i < j: the same contact seen from the other side
    std::swap(c.i, c.j);
    c.normal = -c.normal;  // t flips with n and so does the force on "j": N and T are unchanged
  }
  out.push_back(c);
}

void DemEngine::snapshot(Snapshot& out, bool with_contacts) const {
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
            [](const ContactRecord& a, const ContactRecord& b) {
              return a.i != b.i ? a.i < b.i : a.j < b.j;
            });
}

void DemEngine::intruders(std::vector<BodyState>& out) const {
  out.resize(intruder_count_);
  for (int i = 0; i < intruder_count_; ++i) out[i] = body_state(i);
}

// Everything that evolves: a restored engine continues bit for bit as the saved one would.
std::vector<std::vector<double>*> dynamic_arrays(Particles& p) {
  return {&p.x,  &p.y,  &p.vx,     &p.vy,       &p.angle,    &p.omega,
          &p.fx, &p.fy, &p.torque, &p.basal_fx, &p.basal_fy, &p.basal_torque};
}

constexpr char kStateMagic[] = "granbox-dem-state-2";

std::string DemEngine::save_state() const {
  StateWriter w;
  for (char c : std::string(kStateMagic)) w.value(c);
  w.value(p_.count), w.value(time_), w.value(steps_), w.value(rebuilds_);
  w.vector(order_);
  for (const auto* v : dynamic_arrays(const_cast<Particles&>(p_))) w.vector(*v);
  w.vector(ref_x_), w.vector(ref_y_), w.vector(drive_force_);
  std::vector<SlotForce> force(list_.size());
  for (int k = 0; k < list_.size(); ++k) force[k] = list_.slot_force(k);
  w.vector(list_.first), w.vector(list_.second), w.vector(list_.spring), w.vector(force);
  return w.take();
}

void DemEngine::restore_state(const std::string& bytes) {
  StateReader r(bytes);
  for (char c : std::string(kStateMagic))
    if (r.value<char>() != c) throw std::runtime_error("not a dem engine state");
  if (r.value<int>() != p_.count)
    throw std::runtime_error("dem checkpoint: packing has a different number of disks");
  time_ = r.value<double>(), steps_ = r.value<std::int64_t>(), rebuilds_ = r.value<std::int64_t>();
  std::vector<int> order;
  r.vector(order);
  if (order != order_) throw std::runtime_error("dem checkpoint: made from a different packing");
  for (auto* v : dynamic_arrays(p_)) r.vector(*v);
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

DemEngineInfo DemEngine::info() const {
  std::size_t total = 0;
  for (const auto* v :
       {&p_.x,      &p_.y,      &p_.vx,     &p_.vy,       &p_.angle,    &p_.omega,
        &p_.fx,     &p_.fy,     &p_.torque, &p_.basal_fx, &p_.basal_fy, &p_.basal_torque,
        &p_.radius, &p_.height, &p_.mass,   &p_.inertia,  &p_.inv_mass, &p_.inv_inertia,
        &ref_x_,    &ref_y_,    &next_x_,   &next_y_,     &list_.spring})
    total += bytes(*v);
  total += bytes(p_.partner_class) + bytes(p_.kind) + bytes(list_.first) + bytes(list_.second) +
           bytes(list_.offsets) + bytes(list_.at_first) + bytes(list_.at_second) +
           bytes(list_.contrib) + bytes(list_.constants) + bytes(drive_force_) + bytes(order_) +
           bytes(index_of_);
  return {rayleigh_time_, dt_ / rayleigh_time_, total, rebuilds_, list_.size()};
}

}  // namespace
}  // namespace dem

std::unique_ptr<Engine> make_dem_engine(const Scene& scene, const Packing& packing) {
  return std::make_unique<dem::DemEngine>(scene, packing);
}

DemEngineInfo dem_engine_info(const Engine& engine) {
  const auto* dem_engine = dynamic_cast<const dem::DemEngine*>(&engine);
  if (!dem_engine) throw std::invalid_argument("not a dem engine");
  return dem_engine->info();
}

}  // namespace granbox

namespace granbox {

void set_dem_body_velocity(Engine& engine, int body, const Vec2& velocity, double omega) {
  auto* dem_engine = dynamic_cast<dem::DemEngine*>(&engine);
  if (!dem_engine) throw std::invalid_argument("not a dem engine");
  dem_engine->set_velocity(body, velocity, omega);
}

}  // namespace granbox

namespace granbox {

void set_dem_basal_torque(Engine& engine, bool enabled) {
  auto* dem_engine = dynamic_cast<dem::DemEngine*>(&engine);
  if (!dem_engine) throw std::invalid_argument("not a dem engine");
  dem_engine->set_basal_torque(enabled);
}

}  // namespace granbox
