#include "engines/box2d/contact_readout.h"

#include <box2d/b2_collision.h>

#include "engines/box2d/body_ids.h"

namespace granbox {

namespace {

b2Transform start_transform(int id, const std::vector<b2Transform>& start_transforms) {
  if (id >= 0) return start_transforms[id];
  b2Transform identity;
  identity.SetIdentity();
  return identity;
}

}  // namespace

bool read_contact(const b2Contact& contact, float inv_dt,
                  const std::vector<b2Transform>& start_transforms, ContactReading& out) {
  const b2Manifold& manifold = *contact.GetManifold();
  if (!contact.IsTouching() || manifold.pointCount == 0) return false;
  const b2Fixture* a = contact.GetFixtureA();
  const b2Fixture* b = contact.GetFixtureB();
  out.id_a = b2ids::of(a);
  out.id_b = b2ids::of(b);
  b2WorldManifold world;
  world.Initialize(&manifold, start_transform(out.id_a, start_transforms), a->GetShape()->m_radius,
                   start_transform(out.id_b, start_transforms), b->GetShape()->m_radius);
  out.normal = world.normal;
  // The solver's tangent: b2Cross(normal, 1) = (n.y, -n.x); impulses act on B with + sign.
  const b2Vec2 tangent = b2Cross(world.normal, 1.0f);
  b2Vec2 impulse(0.0f, 0.0f);
  b2Vec2 point(0.0f, 0.0f);
  float separation = world.separations[0];
  for (int k = 0; k < manifold.pointCount; ++k) {
    const b2ManifoldPoint& mp = manifold.points[k];
    impulse += mp.normalImpulse * world.normal + mp.tangentImpulse * tangent;
    point += world.points[k];
    separation = b2Min(separation, world.separations[k]);
  }
  out.point = (1.0f / static_cast<float>(manifold.pointCount)) * point;
  out.force_on_b = inv_dt * impulse;
  out.separation = separation;
  return true;
}

}  // namespace granbox
