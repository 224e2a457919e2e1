// Snapshots of the box2d engine: Box2D state converted back to SI.
#include <algorithm>

#include "core/basal.h"
#include "engines/box2d/box2d_engine_impl.h"
#include "engines/box2d/box2d_units.h"

namespace granbox {

BodyState Box2dEngineImpl::kinematic_state(int id) const {
  const DiskBody& d = disks_[id];
  const b2Body& body = *d.body;
  BodyState s;
  s.id = id;
  s.kind = d.kind;
  s.radius = d.radius;
  // Box2D's own mass and inertia (checked against rho pi r^2 h and m r^2/2 at set-up);
  // a velocity-driven intruder's solver mass is a drive artefact, and a frozen (static)
  // grain has none in Box2D, so their true values.
  const bool artefact = d.velocity_driven || is_frozen(id);
  s.mass = artefact ? d.mass : body.GetMass() / b2units::mass;
  s.inertia = artefact ? d.inertia : body.GetInertia() / b2units::inertia;
  s.position = b2units::from_b2_position(body.GetPosition(), centre_);
  s.angle = body.GetAngle();
  s.velocity = b2units::from_b2(body.GetLinearVelocity(), b2units::velocity);
  s.omega = body.GetAngularVelocity();
  return s;
}

void Box2dEngineImpl::add_contact_force(BodyState& body, const ContactReading& contact,
                                        bool on_b) const {
  const Vec2 force_on_b = b2units::from_b2(contact.force_on_b, b2units::force);
  const Vec2 force = on_b ? force_on_b : Vec2(-force_on_b);
  // Lever arm from the centre where the solver applied the impulse (start of the step).
  const Vec2 centre = b2units::from_b2_position(start_transforms_[body.id].p, centre_);
  const Vec2 arm = b2units::from_b2_position(contact.point, centre_) - centre;
  body.contact_force += force;
  body.contact_torque += arm.x() * force.y() - arm.y() * force.x();
}

b2Vec2 Box2dEngineImpl::basal_impulse(int id) const {
  if (readout_restored_) return restored_.basal_impulse[id];
  return disks_[id].basal ? disks_[id].basal->GetReactionForce(1.0f) : b2Vec2(0.0f, 0.0f);
}

float Box2dEngineImpl::basal_angular_impulse(int id) const {
  if (readout_restored_) return restored_.basal_angular_impulse[id];
  return disks_[id].basal ? disks_[id].basal->GetReactionTorque(1.0f) : 0.0f;
}

void Box2dEngineImpl::finish_forces(BodyState& s) const {
  const DiskBody& d = disks_[s.id];
  const float inv_dt = static_cast<float>(1.0 / substep_);
  s.basal_torque = inv_dt * basal_angular_impulse(s.id) / b2units::torque;
  if (d.velocity_driven) {
    // The plate resists the imposed motion with the rule's force, opposite to V.
    const BasalLimits limits = basal_limits(basal_, d.kind == BodyKind::intruder, d.mass, d.radius,
                                            slip_speed(s.velocity.norm(), s.omega, s.radius));
    const double direction = driving_.velocity > 0 ? 1.0 : (driving_.velocity < 0 ? -1.0 : 0.0);
    s.basal_force = Vec2(-direction * limits.max_force, 0.0);
    // The drive supplies whatever keeps the intruder unaccelerated.
    s.drive_force = -(s.contact_force + s.basal_force);
  } else if (is_frozen(s.id)) {
    // The plate holds a frozen grain against its contacts (below its capacity, else it would
    // have thawed); its joint is not solved meanwhile.
    s.basal_force = -(s.contact_force + external_forces_[s.id]);
    s.basal_torque = -s.contact_torque;
  } else {
    s.basal_force = b2units::from_b2(inv_dt * basal_impulse(s.id), b2units::force);
    if (s.kind == BodyKind::intruder && driving_.mode == DrivingMode::thrust)
      s.drive_force = Vec2(driving_.thrust, 0.0);
  }
  s.drive_force += external_forces_[s.id];
}

ContactRecord Box2dEngineImpl::to_record(const ContactReading& c) const {
  const bool a_first = c.id_a >= 0 && (c.id_b < 0 || c.id_a < c.id_b);
  const Vec2 normal_ab = Vec2(c.normal.x, c.normal.y).normalized();  // unit in double
  const Vec2 force_on_b = b2units::from_b2(c.force_on_b, b2units::force);
  ContactRecord r;
  r.i = a_first ? c.id_a : c.id_b;
  r.j = a_first ? c.id_b : c.id_a;
  r.normal = a_first ? normal_ab : Vec2(-normal_ab);
  const Vec2 force_on_j = a_first ? force_on_b : Vec2(-force_on_b);
  const Vec2 tangent(-r.normal.y(), r.normal.x());
  r.point = b2units::from_b2_position(c.point, centre_);
  r.normal_force = std::max(0.0, force_on_j.dot(r.normal));
  r.tangential_force = force_on_j.dot(tangent);
  r.overlap = std::max(0.0, -static_cast<double>(c.separation) / b2units::length);
  return r;
}

void Box2dEngineImpl::snapshot(Snapshot& out, bool with_contacts) const {
  kinematics(out);  // bodies without forces, no contacts; the forces follow
  const float inv_dt = static_cast<float>(1.0 / substep_);
  const auto add = [&](const ContactReading& reading) {
    if (reading.id_a >= 0) add_contact_force(out.bodies[reading.id_a], reading, false);
    if (reading.id_b >= 0) add_contact_force(out.bodies[reading.id_b], reading, true);
    if (with_contacts) out.contacts.push_back(to_record(reading));
  };
  if (readout_restored_) {
    for (const ContactReading& reading : restored_.contacts) add(reading);
  } else {
    ContactReading reading;
    for (const b2Contact* c = world_->GetContactList(); c; c = c->GetNext())
      if (read_contact(*c, inv_dt, start_transforms_, reading)) add(reading);
  }
  if (with_contacts) {
    std::vector<ContactReading> frozen;
    frozen_contacts(frozen);
    for (const ContactReading& reading : frozen) out.contacts.push_back(to_record(reading));
  }
  for (BodyState& s : out.bodies) finish_forces(s);
  std::sort(out.contacts.begin(), out.contacts.end(),
            [](const ContactRecord& a, const ContactRecord& b) {
              return a.i != b.i ? a.i < b.i : a.j < b.j;
            });
}

void Box2dEngineImpl::kinematics(Snapshot& out) const {
  out.time = time();
  out.step = steps_;
  out.intruder_count = intruder_count_;
  out.bodies.resize(disks_.size());
  for (std::size_t i = 0; i < disks_.size(); ++i)
    out.bodies[i] = kinematic_state(static_cast<int>(i));
  out.contacts.clear();
}

void Box2dEngineImpl::intruders(std::vector<BodyState>& out) const {
  out.resize(intruder_count_);
  const float inv_dt = static_cast<float>(1.0 / substep_);
  ContactReading reading;
  for (int i = 0; i < intruder_count_; ++i) {
    out[i] = kinematic_state(i);
    if (readout_restored_) {
      for (const ContactReading& r : restored_.intruders[i])
        add_contact_force(out[i], r, r.id_b == i);
    } else {
      for (const b2ContactEdge* e = disks_[i].body->GetContactList(); e; e = e->next)
        if (read_contact(*e->contact, inv_dt, start_transforms_, reading))
          add_contact_force(out[i], reading, reading.id_b == i);
    }
    finish_forces(out[i]);
  }
}

}  // namespace granbox
