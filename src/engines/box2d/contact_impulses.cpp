#include "engines/box2d/contact_impulses.h"

#include "engines/box2d/body_ids.h"

namespace granbox {

namespace {

SavedImpulses saved_of(const b2Contact& c) {
  const b2Manifold& m = *c.GetManifold();
  SavedImpulses s;
  s.id_a = b2ids::of(c.GetFixtureA());
  s.id_b = b2ids::of(c.GetFixtureB());
  s.count = m.pointCount;
  for (int k = 0; k < m.pointCount; ++k) {
    s.key[k] = m.points[k].id.key;
    s.normal[k] = m.points[k].normalImpulse;
    s.tangent[k] = m.points[k].tangentImpulse;
  }
  return s;
}

}  // namespace

std::vector<SavedImpulses> save_impulses(const b2Contact* contact_list) {
  std::vector<SavedImpulses> out;
  for (const b2Contact* c = contact_list; c; c = c->GetNext())
    if (c->GetManifold()->pointCount > 0) out.push_back(saved_of(*c));
  return out;
}

void save_contact_impulses(const b2Contact& contact, ImpulseTable& table) {
  if (contact.GetManifold()->pointCount == 0) return;
  const SavedImpulses s = saved_of(contact);
  table[{s.id_a, s.id_b}] = s;
}

void apply_found_impulses(b2Contact& contact, const ImpulseTable& table) {
  const int a = b2ids::of(contact.GetFixtureA()), b = b2ids::of(contact.GetFixtureB());
  float tangent_sign = 1.0f;
  auto found = table.find({a, b});
  if (found == table.end()) {
    found = table.find({b, a});
    tangent_sign = -1.0f;
    if (found == table.end()) return;
  }
  const SavedImpulses& s = found->second;
  b2Manifold& m = *contact.GetManifold();
  for (int k = 0; k < m.pointCount; ++k) {
    b2ManifoldPoint& p = m.points[k];
    for (int j = 0; j < s.count; ++j)
      if (s.key[j] == p.id.key) {
        p.normalImpulse = s.normal[j];
        p.tangentImpulse = tangent_sign * s.tangent[j];
      }
  }
}

void apply_impulses(b2Contact& contact, const ImpulseTable& table) {
  b2Manifold& m = *contact.GetManifold();
  const auto found =
      table.find({b2ids::of(contact.GetFixtureA()), b2ids::of(contact.GetFixtureB())});
  for (int k = 0; k < m.pointCount; ++k) {
    b2ManifoldPoint& p = m.points[k];
    p.normalImpulse = 0.0f;
    p.tangentImpulse = 0.0f;
    if (found == table.end()) continue;
    const SavedImpulses& s = found->second;
    for (int j = 0; j < s.count; ++j)
      if (s.key[j] == p.id.key) {
        p.normalImpulse = s.normal[j];
        p.tangentImpulse = s.tangent[j];
      }
  }
}

}  // namespace granbox
