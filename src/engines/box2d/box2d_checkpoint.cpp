// Checkpoints of the box2d engine: what Box2D 2.4 lets a rebuilt world take over exactly
// (bodies, step count, the adapter's own state and readout), in the layout below. What a
// restored run guarantees: docs/box2d-engine.md, section Checkpoints.
#include <box2d/b2_contact_manager.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include "engines/box2d/body_ids.h"
#include "engines/box2d/box2d_engine_impl.h"
#include "engines/box2d/checkpoint_io.h"

namespace granbox {
namespace {

constexpr std::uint64_t kMagic = 0x33767374'64327862;  // "bx2dstv3", layout version 3
constexpr int kLowestWallId = -4;                      // WallId values are -1..-4

using Pair = std::array<double, 2>;  // a Vec2 as raw doubles

std::vector<Pair> to_pairs(const std::vector<Vec2>& v) {
  std::vector<Pair> out;
  for (const Vec2& x : v) out.push_back({x.x(), x.y()});
  return out;
}

std::vector<Vec2> to_vecs(const std::vector<Pair>& v) {
  std::vector<Vec2> out;
  for (const Pair& x : v) out.emplace_back(x[0], x[1]);
  return out;
}

// The dynamic state of the disks, one vector per field (no padding in the bytes).
struct BodyArrays {
  std::vector<b2Vec2> positions;      // Box2D length units, origin at the cell centre
  std::vector<float> angles;          // rad
  std::vector<b2Vec2> velocities;     // Box2D velocity units
  std::vector<float> omegas;          // rad/s
  std::vector<std::uint8_t> awake;    // 1 awake, 0 asleep
  std::vector<b2Transform> start;     // transforms at the start of the last step
  std::vector<Pair> start_positions;  // initial centres of the velocity drive, m
  std::vector<Pair> external_forces;  // N
};

// The one list of BodyArrays' fields, in the layout's order: writing (a Writer and a const
// BodyArrays), reading (a Reader) and the size check (SizeCheck) walk the same list.
template <class Archive, class Arrays>
void body_fields(Archive& a, Arrays& b) {
  a.vector(b.positions);
  a.vector(b.angles);
  a.vector(b.velocities);
  a.vector(b.omegas);
  a.vector(b.awake);
  a.vector(b.start);
  a.vector(b.start_positions);
  a.vector(b.external_forces);
}

// An "archive" that only checks that every vector holds n elements.
struct SizeCheck {
  std::size_t n = 0;
  bool ok = true;
  template <class T>
  void vector(const std::vector<T>& v) {
    ok = ok && v.size() == n;
  }
};

// The readout's fields, in the layout's order (one list for save_readout and restore_state).
template <class Archive, class Readout>
void readout_fields(Archive& a, Readout& r) {
  a.vector(r.contacts);
  for (auto& list : r.intruders) a.vector(list);
  a.vector(r.basal_impulse);
  a.vector(r.basal_angular_impulse);
  a.vector(r.impulses);
}

bool finite(const b2Vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

void check_bodies(const BodyArrays& b, std::size_t n) {
  SizeCheck sizes{n};
  body_fields(sizes, b);
  if (!sizes.ok) b2checkpoint::Reader::fail("body arrays do not match the packing");
  for (std::size_t i = 0; i < n; ++i)
    if (!finite(b.positions[i]) || !finite(b.velocities[i]) || !std::isfinite(b.angles[i]) ||
        !std::isfinite(b.omegas[i]) || b.awake[i] > 1)
      b2checkpoint::Reader::fail("body " + std::to_string(i) + " has a non-finite state");
}

void check_contacts(const std::vector<ContactReading>& contacts, int n) {
  for (const ContactReading& c : contacts)
    if (c.id_a < kLowestWallId || c.id_a >= n || c.id_b < kLowestWallId || c.id_b >= n)
      b2checkpoint::Reader::fail("contact names a body that does not exist");
}

}  // namespace

void Box2dEngineImpl::save_readout(b2checkpoint::Writer& w) const {
  RestoredReadout now;
  if (readout_restored_) {
    now = restored_;
  } else {
    const float inv_dt = static_cast<float>(1.0 / substep_);
    ContactReading reading;
    for (const b2Contact* c = world_->GetContactList(); c; c = c->GetNext())
      if (read_contact(*c, inv_dt, start_transforms_, reading)) now.contacts.push_back(reading);
    now.intruders.resize(intruder_count_);
    for (int i = 0; i < intruder_count_; ++i)
      for (const b2ContactEdge* e = disks_[i].body->GetContactList(); e; e = e->next)
        if (read_contact(*e->contact, inv_dt, start_transforms_, reading))
          now.intruders[i].push_back(reading);
    now.impulses = save_impulses(world_->GetContactList());
    for (std::size_t i = 0; i < disks_.size(); ++i) {
      now.basal_impulse.push_back(basal_impulse(static_cast<int>(i)));
      now.basal_angular_impulse.push_back(basal_angular_impulse(static_cast<int>(i)));
    }
  }
  readout_fields(w, std::as_const(now));
}

// Box2D scales the warm-start impulses by dt over the previous step's dt (dtRatio), and a
// world that never stepped has no previous step (b2World::m_inv_dt0 = 0, private): its first
// step would start the solver cold whatever the manifolds hold. One step with the basal
// joints switched off gives the world its previous dt and leaves the joints' accumulated
// impulses at zero; everything else it changes is overwritten by the restore.
void Box2dEngineImpl::prime_solver(double previous_step) {
  for (const DiskBody& d : disks_) {
    if (!d.basal) continue;  // frozen: no joint
    d.basal->SetMaxForce(0.0f);
    d.basal->SetMaxTorque(0.0f);
  }
  world_->Step(static_cast<float>(previous_step), settings_.velocity_iterations,
               settings_.position_iterations);
}

std::string Box2dEngineImpl::save_state() const {
  b2checkpoint::Writer w;
  w.value(kMagic);
  w.value<std::uint64_t>(disks_.size());
  w.value<std::int32_t>(intruder_count_);
  w.value(settings_.dt);
  w.value(steps_);
  w.value(substep_);
  w.value(caps_);
  w.value<std::uint8_t>(cap_warned_ ? 1 : 0);
  BodyArrays b;
  for (const DiskBody& d : disks_) {
    b.positions.push_back(d.body->GetPosition());
    b.angles.push_back(d.body->GetAngle());
    b.velocities.push_back(d.body->GetLinearVelocity());
    b.omegas.push_back(d.body->GetAngularVelocity());
    b.awake.push_back(d.body->IsAwake() ? 1 : 0);
  }
  b.start = start_transforms_;
  b.start_positions = to_pairs(start_positions_);
  b.external_forces = to_pairs(external_forces_);
  body_fields(w, std::as_const(b));
  w.vector(frozen_);
  w.vector(held_time_);
  w.value(freeze_counts_);
  save_readout(w);
  return w.take();
}

// Everything is read and checked before anything is changed: a bad state leaves the engine
// as it was.
void Box2dEngineImpl::restore_state(const std::string& bytes) {
  b2checkpoint::Reader r(bytes);
  if (r.value<std::uint64_t>() != kMagic) r.fail("not a box2d engine state");
  if (r.value<std::uint64_t>() != disks_.size() || r.value<std::int32_t>() != intruder_count_)
    r.fail("the state was saved for another packing");
  if (r.value<double>() != settings_.dt) r.fail("the state was saved with another run.box2d.dt");
  const auto steps = r.value<std::int64_t>();
  if (steps < 0) r.fail("negative step count");
  const auto substep = r.value<double>();
  if (!(substep > 0 && substep <= settings_.dt)) r.fail("Box2D step length out of range");
  const auto caps = r.value<Box2dCapCounters>();
  const auto warned = r.value<std::uint8_t>();
  BodyArrays b;
  body_fields(r, b);
  check_bodies(b, disks_.size());
  std::vector<std::uint8_t> frozen;
  std::vector<double> held_time;
  r.vector(frozen);
  r.vector(held_time);
  const auto freeze_counts = r.value<Box2dFreezeCounters>();
  if (frozen.size() != disks_.size() || held_time.size() != disks_.size())
    r.fail("freezing state does not match the packing");
  for (std::size_t i = 0; i < frozen.size(); ++i)
    if (frozen[i] > 1 || (frozen[i] == 1 && static_cast<int>(i) < intruder_count_) ||
        !(held_time[i] >= 0.0))
      r.fail("body " + std::to_string(i) + " has an invalid freezing state");
  RestoredReadout readout;
  readout.intruders.resize(intruder_count_);
  readout_fields(r, readout);
  r.expect_end();
  const int n = static_cast<int>(disks_.size());
  check_contacts(readout.contacts, n);
  for (const SavedImpulses& c : readout.impulses)
    if (c.id_a < kLowestWallId || c.id_a >= n || c.id_b < kLowestWallId || c.id_b >= n ||
        c.count < 1 || c.count > b2_maxManifoldPoints)
      r.fail("contact impulses name a body that does not exist");
  for (const auto& list : readout.intruders) check_contacts(list, n);
  if (readout.basal_impulse.size() != disks_.size() ||
      readout.basal_angular_impulse.size() != disks_.size())
    r.fail("basal readout does not match the packing");

  for (std::size_t i = 0; i < disks_.size(); ++i)
    if (frozen_[i]) thaw(static_cast<int>(i));  // every body dynamic before the state is set
  clear_carried();
  prime_solver(substep);
  for (std::size_t i = 0; i < disks_.size(); ++i) {
    b2Body* body = disks_[i].body;
    body->SetAwake(true);  // so that the velocities below are kept
    body->SetTransform(b.positions[i], b.angles[i]);
    body->SetLinearVelocity(b.velocities[i]);
    body->SetAngularVelocity(b.omegas[i]);
    if (b.awake[i] == 0) body->SetAwake(false);  // a sleeping body's velocities are zero
    if (frozen[i]) {  // as freeze() leaves it: static, without plate joint
      body->SetType(b2_staticBody);
      world_->DestroyJoint(disks_[i].basal);
      disks_[i].basal = nullptr;
    }
  }
  const_cast<b2ContactManager&>(world_->GetContactManager()).FindNewContacts();
  frozen_ = std::move(frozen);
  held_time_ = std::move(held_time);
  freeze_counts_ = freeze_counts;
  steps_ = steps;
  substep_ = substep;
  caps_ = caps;
  cap_warned_ = warned != 0;
  start_transforms_ = b.start;
  start_positions_ = to_vecs(b.start_positions);
  external_forces_ = to_vecs(b.external_forces);
  for (const DiskBody& d : disks_) update_basal_limits(d);
  warm_start_.clear();
  for (const SavedImpulses& c : readout.impulses) warm_start_[{c.id_a, c.id_b}] = c;
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext())
    apply_impulses(*c, warm_start_);  // contacts the first step will not create anew
  restored_ = std::move(readout);
  readout_restored_ = true;
}

}  // namespace granbox
