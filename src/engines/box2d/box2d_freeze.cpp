// Freezing: grains that the plate holds at rest leave the solve as static bodies, and come
// back the moment a load or an approaching body could move them. Why and the rule:
// docs/box2d-engine.md, section Freezing.
//
// The basal rule (src/core/basal.h) holds a grain slower than v' against any in-plane load
// up to its static capacity mu_s m g (torque mu_s m g 2r/3). A grain that sits in that regime
// with its plate joint far from the capacity is at rest and stays there until its contacts
// change; solving it every step changes nothing but the cost. Box2D's own sleeping cannot
// take such grains out: it sleeps whole islands (bodies linked by touching contacts), and the
// region that a moving intruder has compacted is one island with the intruder, which never
// rests. A static body ends the island at the frozen grain, exactly as the plate ends the
// propagation of a load it can hold.
//
// Both decisions are taken at the start of a Box2D step, from the impulses of the step just
// taken (contacts and plate joint) and the velocities now, so that every step's readout is
// that of the bodies the solver saw.
#include <box2d/b2_collision.h>
#include <box2d/b2_contact.h>
#include <box2d/b2_contact_manager.h>
#include <box2d/b2_fixture.h>

#include <cmath>

#include "core/basal.h"
#include "engines/box2d/body_ids.h"
#include "engines/box2d/box2d_engine_impl.h"
#include "engines/box2d/box2d_units.h"

namespace granbox {
namespace {

// Impulse (Box2D units) that contact `contact` applied to `body` in the last step, and its
// angular impulse about the body's centre.
void contact_impulse_on(const b2Contact& contact, const b2Body* body, b2Vec2& impulse,
                        float& angular) {
  const b2Manifold& manifold = *contact.GetManifold();
  const b2Fixture* fa = contact.GetFixtureA();
  const b2Fixture* fb = contact.GetFixtureB();
  b2WorldManifold world;
  world.Initialize(&manifold, fa->GetBody()->GetTransform(), fa->GetShape()->m_radius,
                   fb->GetBody()->GetTransform(), fb->GetShape()->m_radius);
  const b2Vec2 tangent = b2Cross(world.normal, 1.0f);
  const float sign = fb->GetBody() == body ? 1.0f : -1.0f;  // solver impulses act on B with +
  for (int k = 0; k < manifold.pointCount; ++k) {
    const b2ManifoldPoint& mp = manifold.points[k];
    const b2Vec2 j = sign * (mp.normalImpulse * world.normal + mp.tangentImpulse * tangent);
    impulse += j;
    angular += b2Cross(world.points[k] - body->GetPosition(), j);
  }
}

bool moving_other(const b2Body* other) {
  return other->GetType() == b2_dynamicBody && other->IsAwake();
}

}  // namespace

void Box2dEngineImpl::set_up_freezing(const BasalSpec& basal) {
  frozen_.assign(disks_.size(), 0);
  held_time_.assign(disks_.size(), 0.0);
  capacity_force_.resize(disks_.size());
  capacity_torque_.resize(disks_.size());
  surveyed_.assign(disks_.size(), 0);
  approached_.assign(disks_.size(), 0);
  load_.assign(disks_.size(), Vec2::Zero());
  angular_load_.assign(disks_.size(), 0.0);
  for (std::size_t i = 0; i < disks_.size(); ++i) {
    const DiskBody& d = disks_[i];
    const BasalLimits held =
        basal_limits(basal, d.kind == BodyKind::intruder, d.mass, d.radius, 0.0);
    capacity_force_[i] = held.max_force * b2units::force;
    capacity_torque_[i] = held.max_torque * b2units::torque;
  }
}

// What the last step's contacts did to each grain, gathered in one pass over Box2D's contacts
// (they exist only where a body is dynamic, so the frozen bulk costs nothing here):
// - approach: a body near the grain (a broad-phase pair: fattened boxes overlap, ahead of the
//   motion, before the disks touch) carries enough momentum to exceed the grain's hold within
//   one Box2D step of length h, so the grain must be in the solve when they meet. A
//   velocity-driven intruder (solver mass 1e9 m) always counts;
// - load (frozen grains): the impulse and angular impulse its touching contacts with moving
//   bodies applied. Its frozen neighbours exert nothing (they are static to each other);
//   that only makes the test stricter than the plate, never looser.
void Box2dEngineImpl::survey_contacts(double h, bool with_loads) {
  const auto grain_id = [&](const b2Fixture* f) {
    const int id = b2ids::of(f);
    return id >= intruder_count_ ? id : -1;
  };
  const auto touch = [&](int id) {
    if (!surveyed_[id]) surveyed_ids_.push_back(id);
    surveyed_[id] = 1;
  };
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
    const b2Fixture* fixtures[2] = {c->GetFixtureA(), c->GetFixtureB()};
    for (int side = 0; side < 2; ++side) {
      const int id = grain_id(fixtures[side]);
      if (id < 0) continue;
      const b2Body* other = fixtures[1 - side]->GetBody();
      if (!moving_other(other)) continue;
      const double momentum =
          static_cast<double>(other->GetMass()) * other->GetLinearVelocity().Length();
      if (momentum > settings_.thaw_load * capacity_force_[id] * h) {
        touch(id);
        approached_[id] = 1;
      }
      if (with_loads && frozen_[id] && c->IsTouching()) {
        touch(id);
        b2Vec2 impulse(0.0f, 0.0f);
        float angular = 0.0f;
        contact_impulse_on(*c, disks_[id].body, impulse, angular);
        load_[id] += Vec2(impulse.x, impulse.y);
        angular_load_[id] += angular;
      }
    }
  }
}

// True if the surveyed load (and any external force) on the frozen grain exceeds thaw_load of
// its hold.
bool Box2dEngineImpl::overloaded(int id, double h_last) const {
  const Vec2 total = load_[id] + external_forces_[id] * (b2units::force * h_last);
  const double load = settings_.thaw_load;
  return total.norm() > load * capacity_force_[id] * h_last ||
         std::abs(angular_load_[id]) > load * capacity_torque_[id] * h_last;
}

// True if the plate held the awake grain at rest in the last step, far from its capacity.
bool Box2dEngineImpl::held_at_rest(int id, double h_last) const {
  const DiskBody& d = disks_[id];
  if (!(basal_slip_speed(d) < settings_.freeze_speed * basal_.threshold_speed)) return false;
  if (external_forces_[id] != Vec2::Zero()) return false;
  const double load = settings_.freeze_load;
  const double joint = d.basal->GetReactionForce(1.0f).Length();  // impulse of the last step
  const double joint_angular = std::abs(d.basal->GetReactionTorque(1.0f));
  return joint <= load * capacity_force_[id] * h_last &&
         joint_angular <= load * capacity_torque_[id] * h_last;
}

// Box2D destroys a body's contacts when it changes type and creates them anew, cold. The
// contacts with moving neighbours carry a load (a frozen grain is held, not unloaded), so
// their impulses are kept and handed to the re-created contacts as their warm start.
void Box2dEngineImpl::carry_contacts(int id) {
  if (carried_flags_.empty()) carried_flags_.assign(disks_.size(), 0);
  for (const b2ContactEdge* e = disks_[id].body->GetContactList(); e; e = e->next)
    save_contact_impulses(*e->contact, carried_);
  if (!carried_flags_[id]) carried_ids_.push_back(id);
  carried_flags_[id] = 1;
}

void Box2dEngineImpl::clear_carried() {
  if (carried_ids_.empty()) return;
  for (int id : carried_ids_) carried_flags_[id] = 0;
  carried_ids_.clear();
  carried_.clear();
  listener_.set_carried(nullptr, nullptr);
}

void Box2dEngineImpl::freeze(int id) {
  DiskBody& d = disks_[id];
  carry_contacts(id);
  d.body->SetType(b2_staticBody);  // zero velocity; its contacts are rebuilt
  // No plate joint while frozen (Box2D walks every joint each step), and the readout's start
  // transform is the one it now keeps.
  world_->DestroyJoint(d.basal);
  d.basal = nullptr;
  start_transforms_[id] = d.body->GetTransform();
  frozen_[id] = 1;
  held_time_[id] = 0.0;
  ++freeze_counts_.freezes;
}

void Box2dEngineImpl::thaw(int id) {
  DiskBody& d = disks_[id];
  carry_contacts(id);
  d.body->SetType(b2_dynamicBody);  // at rest, awake; mass and inertia from its fixture
  // A fresh plate joint (a frozen grain has none), starting without impulse.
  d.basal = add_basal_joint(*world_, ground_, d.body);
  update_basal_limits(d);
  frozen_[id] = 0;
  held_time_[id] = 0.0;
}

// Called before each Box2D step of length h.
void Box2dEngineImpl::manage_freezing(double h) {
  if (!(settings_.freeze_time > 0)) return;
  bool changed = false;
  const int n = static_cast<int>(disks_.size());
  // The last step's impulses exist only once the world has stepped since it was built or
  // restored (a restored world's plate joints start cold, which would read as "held").
  const bool evaluate = caps_.substeps > 0 && !readout_restored_;
  const double h_last = substep_;
  survey_contacts(h, evaluate);
  for (int id = intruder_count_; id < n; ++id) {
    if (frozen_[id]) {
      if (evaluate && overloaded(id, h_last)) {
        thaw(id);
        ++freeze_counts_.thaws_by_load;
        changed = true;
      } else if (approached_[id]) {
        thaw(id);
        ++freeze_counts_.thaws_by_approach;
        changed = true;
      }
    } else if (evaluate && disks_[id].body->IsAwake()) {
      if (approached_[id] || !held_at_rest(id, h_last)) {
        held_time_[id] = 0.0;
        continue;
      }
      held_time_[id] += h_last;
      if (held_time_[id] >= settings_.freeze_time) {
        freeze(id);
        changed = true;
      }
    }
  }
  for (int id : surveyed_ids_) {
    surveyed_[id] = 0;
    approached_[id] = 0;
    load_[id] = Vec2::Zero();
    angular_load_[id] = 0.0;
  }
  surveyed_ids_.clear();
  if (!changed) return;
  // Box2D would pair the re-typed bodies' proxies only at the end of the coming step, leaving
  // a thawed grain without contacts for that step. Pair them now (public member of the
  // world's contact manager; outside Step, so the world is not locked).
  const_cast<b2ContactManager&>(world_->GetContactManager()).FindNewContacts();
  if (!carried_ids_.empty()) listener_.set_carried(&carried_, &carried_flags_);
  std::int64_t frozen_now = 0;
  for (int id = intruder_count_; id < n; ++id) frozen_now += frozen_[id];
  freeze_counts_.most_frozen = std::max(freeze_counts_.most_frozen, frozen_now);
}

// Contacts between two frozen grains, or a frozen grain and a wall, do not exist in Box2D
// (static bodies do not collide). Geometry gives them back for snapshots, with zero force:
// the plate, not the neighbour, holds a frozen grain.
void Box2dEngineImpl::frozen_contacts(std::vector<ContactReading>& out) const {
  out.clear();
  if (!(settings_.freeze_time > 0)) return;
  const int n = static_cast<int>(disks_.size());
  const float hx = static_cast<float>(centre_.x() * b2units::length);
  const float hy = static_cast<float>(centre_.y() * b2units::length);
  struct Query : b2QueryCallback {
    std::vector<int> ids;
    bool ReportFixture(b2Fixture* f) override {
      ids.push_back(b2ids::of(f));
      return true;
    }
  } query;
  for (int i = intruder_count_; i < n; ++i) {
    if (!frozen_[i]) continue;
    const b2Body* body = disks_[i].body;
    const b2Vec2 c = body->GetPosition();
    const float r = body->GetFixtureList()->GetShape()->m_radius;
    query.ids.clear();
    b2AABB box;
    box.lowerBound = c - b2Vec2(r, r);
    box.upperBound = c + b2Vec2(r, r);
    world_->QueryAABB(&query, box);
    for (int j : query.ids) {
      if (j <= i || !frozen_[j]) continue;
      const b2Vec2 cj = disks_[j].body->GetPosition();
      const float rj = disks_[j].body->GetFixtureList()->GetShape()->m_radius;
      const b2Vec2 d = cj - c;
      const float dist = d.Length();
      if (!(dist < r + rj) || dist <= 0.0f) continue;
      ContactReading reading;
      reading.id_a = i;
      reading.id_b = j;
      reading.normal = (1.0f / dist) * d;
      reading.point = 0.5f * ((c + r * reading.normal) + (cj - rj * reading.normal));
      reading.force_on_b.SetZero();
      reading.separation = dist - r - rj;
      out.push_back(reading);
    }
    // Walls: inner faces at x = -hx, hx and y = -hy, hy (Box2D coordinates).
    const struct {
      int id;
      float gap;  // centre to face, along the inward normal
      b2Vec2 inward;
    } walls[4] = {{wall_left, c.x + hx, b2Vec2(1, 0)},
                  {wall_right, hx - c.x, b2Vec2(-1, 0)},
                  {wall_bottom, c.y + hy, b2Vec2(0, 1)},
                  {wall_top, hy - c.y, b2Vec2(0, -1)}};
    for (const auto& w : walls) {
      if (!(w.gap < r)) continue;
      ContactReading reading;
      reading.id_a = w.id;  // the wall is fixture A, as in Box2D's polygon-circle contacts
      reading.id_b = i;
      reading.normal = w.inward;
      reading.point = c - (0.5f * (r + w.gap)) * w.inward;
      reading.force_on_b.SetZero();
      reading.separation = w.gap - r;
      out.push_back(reading);
    }
  }
}

}  // namespace granbox
