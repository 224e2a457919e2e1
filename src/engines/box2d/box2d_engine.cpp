#include "engines/box2d/box2d_engine.h"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/basal.h"
#include "core/error.h"
#include "engines/box2d/box2d_engine_impl.h"
#include "engines/box2d/box2d_settings.h"
#include "engines/box2d/box2d_units.h"

namespace granbox {
namespace {

// Box2D allocates its island and contact-solver arrays with malloc on every step once they
// outgrow its 100 KB stack allocator (any cell of thousands of grains). With glibc's default
// thresholds each step maps fresh pages and trims them again: page faults took ~40 % of a
// step in the single-intruder cell. Keeping freed memory in the process removes that (same
// results, bench/RESULTS.md). Process-wide, but only an allocator policy; set once.
void keep_freed_memory() {
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);   // glibc's maximum: blocks below 32 MB from the heap
    mallopt(M_TRIM_THRESHOLD, 512 << 20);  // do not give the heap top back below 512 MB
    return true;
  }();
  (void)done;
}

void validate(const Scene& scene, const Packing& packing) {
  const std::string& file = scene.source_path;
  if (scene.cell.periodic_x || packing.periodic_x)
    throw InputError(file, 0, "cell.periodic_x",
                     "the box2d engine has no periodic boundaries (Box2D cannot connect "
                     "contacts across the seam); use walls or engine = \"dem\"");
  const Box2dSettings& s = box2d_settings(scene.run);
  if (!(s.dt > 0)) throw InputError(file, 0, "run.box2d.dt", "must be > 0");
  if (s.velocity_iterations < 1)
    throw InputError(file, 0, "run.box2d.velocity_iterations", "must be >= 1");
  if (s.position_iterations < 0)
    throw InputError(file, 0, "run.box2d.position_iterations", "must be >= 0");
  if (s.restitution_threshold < 0)
    throw InputError(file, 0, "run.box2d.restitution_threshold", "must be >= 0");
  if (!(s.push_threshold_factor >= 0))
    throw InputError(file, 0, "run.box2d.push_threshold_factor", "must be >= 0");
  if (!(s.substep_motion > 0)) throw InputError(file, 0, "run.box2d.substep_motion", "must be > 0");
  if (s.max_substeps < 1) throw InputError(file, 0, "run.box2d.max_substeps", "must be >= 1");
  if (packing.intruder_count < 0 || packing.intruder_count > static_cast<int>(packing.disks.size()))
    throw std::invalid_argument("box2d engine: packing intruder_count out of range");
  for (std::size_t i = 0; i < packing.disks.size(); ++i) {
    const bool intruder = static_cast<int>(i) < packing.intruder_count;
    if ((packing.disks[i].kind == BodyKind::intruder) != intruder)
      throw std::invalid_argument("box2d engine: packing intruders must come first");
    if (!(packing.disks[i].radius > 0))
      throw std::invalid_argument("box2d engine: disk radius must be > 0");
  }
}

}  // namespace

Box2dEngineImpl::Box2dEngineImpl(const Scene& scene, const Packing& packing)
    : settings_(box2d_settings(scene.run)),
      driving_(scene.driving),
      basal_(scene.basal),
      intruder_count_(packing.intruder_count),
      centre_(0.5 * packing.length_x, 0.5 * packing.length_y),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      listener_(
          scene.pairs, packing.intruder_count,
          static_cast<float>(box2d_settings(scene.run).restitution_threshold * b2units::velocity)) {
  world_->SetAllowSleeping(settings_.allow_sleeping);
  world_->SetContinuousPhysics(false);  // steps move bodies far less than a radius
  world_->SetSubStepping(false);
  world_->SetWarmStarting(settings_.warm_starting);
  world_->SetContactListener(&listener_);
  b2BodyDef ground_def;  // static anchor of the basal joints, without fixtures
  ground_ = world_->CreateBody(&ground_def);
  create_walls(*world_, packing.length_x, packing.length_y);
  disks_ = create_disks(*world_, ground_, scene, packing);
  // A thrust intruder at rest against the grains closes on them at F_T dt / M after the force
  // of one step: below a few times that, a contact of an intruder is pushed, not struck.
  if (driving_.mode == DrivingMode::thrust && intruder_count_ > 0) {
    double lightest = disks_[0].mass;
    for (int i = 1; i < intruder_count_; ++i) lightest = std::min(lightest, disks_[i].mass);
    const double push = settings_.push_threshold_factor * driving_.thrust * settings_.dt / lightest;
    listener_.set_intruder_threshold(static_cast<float>(push * b2units::velocity));
  }
  set_up_freezing(scene.basal);
  substep_ = settings_.dt;
  min_radius_ = 0.5 * scene.grains.small_diameter;
  for (const Disk& d : packing.disks) start_positions_.push_back(d.position);
  external_forces_.assign(disks_.size(), Vec2::Zero());
  impose_driven_velocities(0.0);
  for (const DiskBody& d : disks_) update_basal_limits(d);
  record_start_transforms();
}

// The number of equal Box2D steps this step is split into: the fastest body (at its velocity
// now) moves at most substep_motion small-grain radii per Box2D step, so that a contact
// that forms is found at a penetration of about that much at most (a rigid contact exists only
// once the disks overlap). Depends on the state only, so a restored run splits as the original.
int Box2dEngineImpl::substeps_for_fastest_body() const {
  double fastest = 0.0;  // m/s
  for (const DiskBody& d : disks_)
    if (d.body->IsAwake())
      fastest = std::max(fastest, static_cast<double>(d.body->GetLinearVelocity().Length()));
  fastest /= b2units::velocity;
  const double allowed = settings_.substep_motion * min_radius_;  // m per Box2D step
  const double needed = std::ceil(fastest * settings_.dt / allowed - 1e-9);
  if (!(needed > 1.0)) return 1;
  return needed >= settings_.max_substeps ? settings_.max_substeps : static_cast<int>(needed);
}

void Box2dEngineImpl::step() {
  const int n = substeps_for_fastest_body();
  if (n > 1) ++caps_.substepped_steps;
  caps_.max_substeps_used = std::max(caps_.max_substeps_used, n);
  if (n == settings_.max_substeps && n > 1) ++caps_.substep_cap_steps;
  const double h = settings_.dt / n;
  for (int k = 0; k < n; ++k) {
    manage_freezing(h);
    if (readout_restored_) listener_.set_warm_start(&warm_start_);
    readout_restored_ = false;
    record_start_transforms();
    apply_forces();
    world_->Step(static_cast<float>(h), settings_.velocity_iterations,
                 settings_.position_iterations);
    listener_.set_warm_start(nullptr);
    warm_start_.clear();
    clear_carried();
    substep_ = h;
    ++caps_.substeps;
    check_caps(h);
    // The driven path and the basal limits follow each Box2D step; the last one ends
    // exactly at the step's time.
    const bool last = k + 1 == n;
    if (last) ++steps_;
    impose_driven_velocities(last ? time()
                                  : static_cast<double>(steps_) * settings_.dt + (k + 1) * h);
    // A sleeping or frozen body has zero velocity: its limits are the static ones already.
    for (const DiskBody& d : disks_)
      if (d.body->IsAwake()) update_basal_limits(d);
    accumulate_profile();
  }
}

void Box2dEngineImpl::apply_forces() {
  if (driving_.mode == DrivingMode::thrust) {
    const b2Vec2 thrust(static_cast<float>(driving_.thrust * b2units::force), 0.0f);
    // wake = false: an intruder whose island Box2D has put to sleep (every body in it below the
    // sleep tolerance for 0.5 s: the thrust held by the grains and the plate) stays asleep,
    // a state that is at rest and stays so; anything that moves and touches the island wakes
    // it, and the thrust acts again from that step. A moving intruder never sleeps.
    for (int i = 0; i < intruder_count_; ++i) disks_[i].body->ApplyForceToCenter(thrust, false);
  }
  for (std::size_t i = 0; i < disks_.size(); ++i)
    if (external_forces_[i] != Vec2::Zero())
      disks_[i].body->ApplyForceToCenter(b2units::to_b2(external_forces_[i], b2units::force), true);
}

// An imposed velocity: each velocity-driven intruder is put back on its exact path
// x0 + V t, y0 (double precision, so float rounding cannot accumulate) at velocity (V, 0).
void Box2dEngineImpl::impose_driven_velocities(double t) {
  if (driving_.mode != DrivingMode::velocity) return;
  const b2Vec2 velocity(static_cast<float>(driving_.velocity * b2units::velocity), 0.0f);
  for (int i = 0; i < intruder_count_; ++i) {
    b2Body* body = disks_[i].body;
    const Vec2 target = start_positions_[i] + Vec2(driving_.velocity * t, 0.0);
    body->SetTransform(b2units::to_b2_position(target, centre_), body->GetAngle());
    body->SetLinearVelocity(velocity);
  }
}

// basal_limits (src/core/basal.h) from the disk's current state, for the next step.
void Box2dEngineImpl::update_basal_limits(const DiskBody& disk) {
  if (!disk.basal) return;  // frozen: the plate holds it without a joint
  const double slip = basal_slip_speed(disk);
  const BasalLimits limits =
      basal_limits(basal_, disk.kind == BodyKind::intruder, disk.mass, disk.radius, slip);
  // A velocity-driven disk's basal force is applied analytically (see finish_forces).
  const double max_force = disk.velocity_driven ? 0.0 : limits.max_force;
  disk.basal->SetMaxForce(static_cast<float>(max_force * b2units::force));
  disk.basal->SetMaxTorque(static_cast<float>(limits.max_torque * b2units::torque));
}

void Box2dEngineImpl::check_caps(double step_length) {
  const float h = static_cast<float>(step_length);
  double worst = 0.0;
  int worst_id = -1;
  for (std::size_t i = 0; i < disks_.size(); ++i) {
    const b2Body& body = *disks_[i].body;
    if (!body.IsAwake()) continue;  // at rest
    const double translation = body.GetLinearVelocity().Length() * h / b2_maxTranslation;
    const double rotation = std::abs(body.GetAngularVelocity()) * h / b2_maxRotation;
    caps_.max_translation_fraction = std::max(caps_.max_translation_fraction, translation);
    caps_.max_rotation_fraction = std::max(caps_.max_rotation_fraction, rotation);
    if (std::max(translation, rotation) > worst) {
      worst = std::max(translation, rotation);
      worst_id = static_cast<int>(i);
    }
  }
  if (worst < 0.5) return;
  ++caps_.near_cap_steps;
  if (cap_warned_) return;
  cap_warned_ = true;
  std::fprintf(stderr,
               "granbox box2d: warning: at t = %.6g s body %d moved %.0f%% of Box2D's per-step "
               "motion cap (b2_maxTranslation = 2 mm, b2_maxRotation = pi/2); above 100%% "
               "Box2D silently slows it. Reduce run.box2d.dt (now %.3g s, Box2D step %.3g s) "
               "or raise run.box2d.max_substeps.\n",
               time(), worst_id, 100.0 * worst, settings_.dt, step_length);
}

void Box2dEngineImpl::accumulate_profile() {
  const b2Profile& p = world_->GetProfile();
  profile_.step += p.step;
  profile_.collide += p.collide;
  profile_.solve += p.solve;
  profile_.solve_init += p.solveInit;
  profile_.solve_velocity += p.solveVelocity;
  profile_.solve_position += p.solvePosition;
  profile_.broadphase += p.broadphase;
}

std::vector<std::pair<std::string, double>> Box2dEngineImpl::diagnostics() const {
  const auto d = [](std::int64_t v) { return static_cast<double>(v); };
  return {{"box2d_steps", d(caps_.substeps)},
          {"substepped_steps", d(caps_.substepped_steps)},
          {"max_substeps_used", caps_.max_substeps_used},
          {"substep_cap_steps", d(caps_.substep_cap_steps)},
          {"near_motion_cap_steps", d(caps_.near_cap_steps)},
          {"max_translation_cap_fraction", caps_.max_translation_fraction},
          {"max_rotation_cap_fraction", caps_.max_rotation_fraction},
          {"freezes", d(freeze_counts_.freezes)},
          {"thaws_by_load", d(freeze_counts_.thaws_by_load)},
          {"thaws_by_approach", d(freeze_counts_.thaws_by_approach)},
          {"most_frozen", d(freeze_counts_.most_frozen)},
          {"frozen_at_end", world_stats().frozen_bodies},
          // m/s: contacts of an intruder closing slower than this are inelastic
          {"intruder_restitution_threshold_m_s",
           std::max(settings_.restitution_threshold,
                    static_cast<double>(listener_.intruder_threshold()) / b2units::velocity)}};
}

std::vector<std::pair<std::string, double>> Box2dEngineImpl::census() const {
  const Box2dWorldStats s = world_stats();
  return {{"awake_bodies", double(s.awake_bodies)},
          {"frozen_bodies", double(s.frozen_bodies)},
          {"disks", double(disks_.size())},
          {"touching_contacts", double(s.touching_contacts)},
          {"awake_held", double(s.awake_held)}};
}

Box2dWorldStats Box2dEngineImpl::world_stats() const {
  Box2dWorldStats stats;
  stats.contacts = world_->GetContactCount();
  for (const b2Contact* c = world_->GetContactList(); c; c = c->GetNext())
    stats.touching_contacts += c->IsTouching() ? 1 : 0;
  for (const DiskBody& d : disks_) stats.awake_bodies += d.body->IsAwake() ? 1 : 0;
  for (std::uint8_t f : frozen_) stats.frozen_bodies += f;
  for (std::size_t i = intruder_count_; i < disks_.size(); ++i) {
    const DiskBody& d = disks_[i];
    if (!d.body->IsAwake()) continue;
    stats.awake_static += basal_sliding(basal_, basal_slip_speed(d)) ? 0 : 1;
    stats.awake_held += steps_ > 0 && held_at_rest(static_cast<int>(i), substep_) ? 1 : 0;
  }
  return stats;
}

void Box2dEngineImpl::record_start_transforms() {
  start_transforms_.resize(disks_.size());
  for (std::size_t i = 0; i < disks_.size(); ++i)
    if (frozen_.empty() || !frozen_[i]) start_transforms_[i] = disks_[i].body->GetTransform();
}

void Box2dEngineImpl::set_velocity(int body, const Vec2& velocity, double omega) {
  DiskBody& d = disks_.at(body);
  if (is_frozen(body)) {
    thaw(body);
    const_cast<b2ContactManager&>(world_->GetContactManager()).FindNewContacts();
    listener_.set_carried(&carried_, &carried_flags_);
  }
  d.body->SetLinearVelocity(b2units::to_b2(velocity, b2units::velocity));
  d.body->SetAngularVelocity(static_cast<float>(omega));
  update_basal_limits(d);
}

void Box2dEngineImpl::set_external_force(int body, const Vec2& force) {
  external_forces_.at(body) = force;
}

std::unique_ptr<Box2dEngine> make_box2d_with_diagnostics(const Scene& scene,
                                                         const Packing& packing) {
  validate(scene, packing);
  keep_freed_memory();
  return std::make_unique<Box2dEngineImpl>(scene, packing);
}

std::unique_ptr<Engine> make_box2d_engine(const Scene& scene, const Packing& packing) {
  return make_box2d_with_diagnostics(scene, packing);
}

}  // namespace granbox
